"""ParaView rendering of a wave/ice run in the style of the seed's Figs. 9-14: the particles as
spheres coloured by sigma_xx/E (blue tension, red compression, as in the seed) and the bonds
broken so far as black points where they broke, one picture per VTK frame
(RUN/paraview_<step>.png).

Run with ParaView's Python (Debian package paraview):
  pvpython scripts/paraview-wave.py RUN_DIR [--limit 2e-4] [--exaggerate 4] [--width 2400]
  e.g. pvpython --force-offscreen-rendering scripts/paraview-wave.py out/wave/case2-1_coarse
Without a display, run it under xvfb-run. In the ParaView GUI, open RUN/particles_*.vtp (one
time series) and RUN/bonds.pvd instead; this script sets up the same picture for batch use.
Bad arguments stop with a one-line message (exit 2), a picture that cannot be written with
'cannot write FILE: why' (exit 1).
"""
import errno
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))   # pvpython: find icecli beside it
import icecli as ic   # noqa: E402


def frames(run):
    return sorted(int(f[10:-4]) for f in os.listdir(run) if f.startswith("particles_") and f[10:-4].isdigit())


def main():
    ap = ic.Parser(__doc__)
    ap.add_argument("run", type=ic.in_dir, help="a run folder of input/wave/wave.in (scripts/run-wave)")
    ap.add_argument("--limit", type=ic.positive, default=2e-4, help="colour range +-limit of sigma_xx/E")
    ap.add_argument("--exaggerate", type=ic.positive, default=4.0, help="vertical exaggeration")
    ap.add_argument("--width", type=ic.number(int, 100), default=2400, help="picture width in pixels (>= 100)")
    a = ap.parse_args()
    steps = frames(a.run)
    if not steps:
        ap.error("no particles_<step>.vtp in %s" % a.run)
    try:
        from paraview import simple as pv
    except ImportError:
        ic.fail("needs ParaView's Python: run it with pvpython (Debian package paraview)", 2)
    view = pv.CreateRenderView()
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0   # ParaView 5.10 and later
    except AttributeError:
        pass
    lut = pv.GetColorTransferFunction("sxx_E")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ApplyPreset("Cool to Warm", True)
    lut.InvertTransferFunction()                 # tension (positive) blue, as in the seed
    height = max(200, a.width // 4)
    for step in steps:
        for s in list(pv.GetSources().values()):
            pv.Delete(s)
        parts = pv.XMLPolyDataReader(FileName=[os.path.join(a.run, "particles_%d.vtp" % step)])
        spheres = pv.Glyph(Input=parts, GlyphType="Sphere")   # each particle at its diameter
        spheres.ScaleArray = ["POINTS", "radius"]
        spheres.ScaleFactor = 2.0
        spheres.GlyphMode = "All Points"
        stretched = pv.Transform(Input=spheres)
        stretched.Transform.Scale = [1.0, a.exaggerate, 1.0]
        d = pv.Show(stretched, view)
        pv.ColorBy(d, ("POINTS", "sxx_E"))
        lut.RescaleTransferFunction(-a.limit, a.limit)
        d.LookupTable = lut
        breaks = os.path.join(a.run, "bonds_%d_breaks.vtp" % step)
        if os.path.exists(breaks):
            b = pv.Transform(Input=pv.XMLPolyDataReader(FileName=[breaks]))
            b.Transform.Scale = [1.0, a.exaggerate, 1.0]
            b.Transform.Translate = [0.0, 0.0, 1.0]   # in front of the spheres
            db = pv.Show(b, view)
            db.SetRepresentationType("Points")
            db.ColorArrayName = [None, ""]
            db.AmbientColor = db.DiffuseColor = [0, 0, 0]
            db.PointSize = 3
        d.SetScalarBarVisibility(view, True)
        bar = pv.GetScalarBar(lut, view)
        bar.Title = "sigma_xx / E"
        bar.ComponentTitle = ""
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
        bar.Orientation = "Horizontal"
        bar.WindowLocation = "Any Location"
        bar.Position = [0.4, 0.02]
        bar.ScalarBarLength = 0.2
        bar.ScalarBarThickness = 6
        bar.TitleFontSize = bar.LabelFontSize = 5
        bar.RangeLabelFormat = "%-#6.1e"
        # fit the floe's width into the picture (parallel projection, looking along -z)
        x0, x1, y0, y1, _, _ = stretched.GetDataInformation().GetBounds()
        view.CameraParallelProjection = 1
        scale = 0.52 * (x1 - x0) * height / a.width   # half the visible height
        centre = [0.5 * (x0 + x1), 0.5 * (y0 + y1) - 0.3 * scale]   # the floe above the colour bar
        view.CameraFocalPoint = centre + [0.0]
        view.CameraPosition = centre + [10.0]
        view.CameraViewUp = [0, 1, 0]
        view.CameraParallelScale = scale
        out = os.path.join(a.run, "paraview_%d.png" % step)
        with ic.atomic(out) as tmp:
            if pv.SaveScreenshot(tmp, view, ImageResolution=[a.width, height]) is False:
                raise OSError(errno.EIO, "ParaView could not save the picture")
        print("paraview-wave: %s" % out)


if __name__ == "__main__":
    ic.main(main)
