"""ParaView pictures of a wave/ice run (its run.pvd) in the style of the seed's Figs. 9-14: the
particles as spheres of their true size coloured by sigma_xx/E (the seed's scale: blue tension,
red compression, a labelled colour bar), the crack faces as thick black lines, the breaks as
small black arrows along the broken bonds, a title with the case (from result.json) and tau,
axes in metres; per frame a picture of the whole floe and a zoom around its largest tension.

Batch (Debian: apt-get install paraview xvfb; ParaView's Python conflicts with python3-vtk9,
which libvtk9-dev pulls in, so use a machine or chroot without the build's packages):
  xvfb-run -a pvpython scripts/paraview-wave.py RUN_DIR [--tau all|last|0.5,1] [--out DIR]
               [--exaggerate 1] [--limit 2e-4] [--width 2400] [--zoom 6]
  writes DIR/paraview_tau<T>.png and DIR/paraview_tau<T>_zoom.png (DIR: RUN_DIR by default).
  Debian's ParaView is built for X: without a display pvpython crashes, hence xvfb-run.
GUI, the same picture as a live pipeline (time = tau, all frames), from the repository root:
  ICE_RUN=RUN_DIR paraview --script=scripts/paraview-wave.py
  (ICE_PICTURE=FILE.png also saves the GUI's first view as a picture.)
A run.pvd or frame that ParaView cannot read stops with a line naming it (exit 2), a picture
that cannot be written with 'cannot write FILE: why' (exit 1); bad arguments exit 2.

--exaggerate F draws the vertical deflection F times by moving the points (each by (F - 1) w(x),
w the floe's mid-line deflection), never by stretching: spheres stay round; 1 = true aspect.
"""
import builtins   # pvpython puts paraview.simple's names (max, min, ...) into __main__
import errno
import os
import sys
import tempfile

# pvpython: find icecli and wavecases beside it; paraview --script runs it without __file__,
# from the repository root
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else os.path.abspath("scripts"))
import icecli as ic   # noqa: E402
import wavecases as wc   # noqa: E402

PARTS = ("particles", "bonds", "breaks", "cracks")   # the blocks of run.pvd (dump ice/vtk)
EXAGGERATE = """
import numpy as np
import wavecases
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet
out = self.GetOutputDataObject(0)
out.DeepCopy(self.GetInputDataObject(0, 0))
leaves = list(dsa.WrapDataObject(out))                 # particles, bonds, breaks, cracks
centres = np.array(leaves[0].Points)
for leaf in leaves:
    if leaf.GetNumberOfPoints():
        leaf.Points = wavecases.exaggerate(np.array(leaf.Points), centres, %r, %r)
"""


class Messages:
    """VTK's errors and warnings, into a file (pvpython prints them and goes on)."""

    def __init__(self):
        from vtkmodules.vtkCommonCore import vtkFileOutputWindow, vtkOutputWindow
        sys.stdout = open(1, "w", buffering=1, closefd=False)   # keep print() out of the window
        sys.stderr = open(2, "w", buffering=1, closefd=False)
        self.path = tempfile.mkstemp(suffix=".log")[1]
        w = vtkFileOutputWindow()
        w.SetFileName(self.path)
        w.SetAppend(1)
        w.SetFlush(1)
        vtkOutputWindow.SetInstance(w)
        self.window = w

    def check(self, what):
        text = open(self.path, errors="replace").read()
        if "ERR|" in text or "Error" in text or "WARN|" in text:
            line = next((l for l in text.splitlines() if "ERR|" in l or "Error" in l or "WARN|" in l), text)
            ic.fail("%s: ParaView could not read it: %s" % (what, line.strip()[-300:]), 2)


def timesteps(reader):
    """The reader's times as a list (ParaView gives a property, or one number for one frame)."""
    tv = reader.TimestepValues
    return [float(v) for v in tv] if hasattr(tv, "__len__") else [float(tv)]


def pipeline(pv, run, view, factor, limit):
    """The readers, filters and displays; returns (reader, particles source, the length L)."""
    reader = pv.PVDReader(FileName=os.path.join(run, "run.pvd"))
    reader.UpdatePipeline(timesteps(reader)[0])
    x0, x1 = reader.GetDataInformation().GetBounds()[:2]
    L = x1 - x0
    src = reader
    if factor != 1:
        src = pv.ProgrammableFilter(Input=reader, Script=EXAGGERATE % (factor, L), CopyArrays=1)
    block = {p: pv.ExtractBlock(Input=src, Selectors=["/Root/" + p]) for p in PARTS}
    spheres = pv.Glyph(Input=block["particles"], GlyphType="Sphere")   # each particle at its diameter
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0
    spheres.GlyphMode = "All Points"
    spheres.GlyphType.ThetaResolution = spheres.GlyphType.PhiResolution = 12
    d = pv.Show(spheres, view)
    pv.ColorBy(d, ("POINTS", "sxx_E"))
    lut = pv.GetColorTransferFunction("sxx_E")
    lut.ApplyPreset("Cool to Warm", True)
    lut.InvertTransferFunction()                 # tension (positive) blue, as in the seed
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(-limit, limit)
    d.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "sigma_xx / E  (blue: tension, red: compression)"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Lower Center"
    bar.ScalarBarLength = 0.3
    bar.ScalarBarThickness = 16
    bar.TitleFontSize, bar.LabelFontSize = 20, 18
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = bar.RangeLabelFormat = "%-#6.1e"
    cracks = pv.Show(block["cracks"], view)
    cracks.SetRepresentationType("Wireframe")
    cracks.ColorArrayName = [None, ""]
    cracks.AmbientColor = cracks.DiffuseColor = [0, 0, 0]
    cracks.LineWidth = 4.0
    cracks.Position = [0, 0, 0.2]                 # in front of the spheres
    arrows = pv.Glyph(Input=block["breaks"], GlyphType="Arrow")
    arrows.OrientationArray = ["POINTS", "direction"]
    arrows.ScaleArray = ["POINTS", "No scale array"]
    arrows.ScaleFactor = 0.15
    arrows.GlyphMode = "All Points"
    arrows.GlyphTransform.Translate = [-0.5, 0, 0]   # centred on the break
    a = pv.Show(arrows, view)
    a.ColorArrayName = [None, ""]
    a.AmbientColor = a.DiffuseColor = [0, 0, 0]
    a.Position = [0, 0, 0.3]
    pv.Hide(block["bonds"], view)
    stamp = pv.AnnotateTimeFilter(Input=reader, Format="tau = {time:.2f}")
    s = pv.Show(stamp, view)
    s.WindowLocation = "Upper Left Corner"
    s.Color = [0, 0, 0]
    s.FontSize = 22
    head = pv.Text(Text=wc.case_title(run) + "\n" + ("true aspect" if factor == 1 else
                                            "vertical deflection drawn x%g (positions, not shapes)" % factor))
    h = pv.Show(head, view)
    h.WindowLocation = "Upper Center"
    h.Color = [0, 0, 0]
    h.FontSize = 20
    view.AxesGrid.Visibility = 1
    view.AxesGrid.XTitle, view.AxesGrid.YTitle, view.AxesGrid.ZTitle = "x (m)", "y (m)", ""
    for k in ("XTitleColor", "YTitleColor", "XLabelColor", "YLabelColor", "GridColor"):
        setattr(view.AxesGrid, k, [0, 0, 0])
    view.AxesGrid.ShowEdges = 0
    view.AxesGrid.AxesToLabel = 3                # x and y only
    view.AxesGrid.XTitleFontSize = view.AxesGrid.YTitleFontSize = 18
    view.AxesGrid.XLabelFontSize = view.AxesGrid.YLabelFontSize = 16
    return reader, block["particles"], L


def frame_camera(view, bounds, width, height, fill=0.6, margin=1.05):
    """Parallel projection along -z onto bounds (x0, x1, y0, y1), within the middle `fill` of the
    picture's height (the title above, the colour bar below)."""
    x0, x1, y0, y1 = bounds
    view.CameraParallelProjection = 1
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    view.CameraFocalPoint = [cx, cy, 0.0]
    view.CameraPosition = [cx, cy, 50.0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = margin * builtins.max(0.5 * (y1 - y0) / fill, 0.5 * (x1 - x0) * height / width)


def main():
    ap = ic.Parser(__doc__)
    ap.add_argument("run", type=ic.in_dir, help="a run folder of input/wave/wave.in (scripts/run-wave)")
    ap.add_argument("--tau", default="all", help="frames: all, last, or tau values such as 0.5,1,1.5,2")
    ap.add_argument("--out", type=ic.in_dir, help="folder of the pictures (default RUN_DIR)")
    ap.add_argument("--exaggerate", type=ic.positive, default=1.0, help="vertical exaggeration of the deflection")
    ap.add_argument("--limit", type=ic.positive, default=2e-4, help="colour range +-limit of sigma_xx/E")
    ap.add_argument("--width", type=ic.number(int, 100), default=2400, help="picture width in pixels (>= 100)")
    ap.add_argument("--zoom", type=ic.positive, default=6.0, help="width of the zoom picture [m]")
    gui = len(sys.argv) <= 1 and os.environ.get("ICE_RUN")
    a = ap.parse_args([os.environ["ICE_RUN"]] if gui else None)
    if not os.path.isfile(os.path.join(a.run, "run.pvd")):
        ic.fail("no frames: %s has no run.pvd (run input/wave/wave.in with dump ice/vtk)" % a.run, 2)
    try:
        from paraview import simple as pv
    except ImportError:
        ic.fail("needs ParaView's Python: run it with pvpython (Debian package paraview)", 2)
    messages = None if gui else Messages()   # the GUI shows its own Output Messages window
    view = pv.GetActiveViewOrCreate("RenderView") if gui else pv.CreateRenderView()
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0   # ParaView 5.10 and later
    except AttributeError:
        pass
    view.Background = [1, 1, 1]
    reader, particles, L = pipeline(pv, a.run, view, a.exaggerate, a.limit)
    times = timesteps(reader)
    for t in times if messages else []:   # batch: every frame read first, a bad one stops
        reader.UpdatePipeline(t)
        messages.check(os.path.join(a.run, "run.pvd") + " at tau = %g" % t)
    if gui:
        view.ViewTime = times[-1]   # the GUI's time bar lists the frames; the last shown first
        x0, x1, y0, y1 = reader.GetDataInformation().GetBounds()[:4]
        frame_camera(view, (x0, x1, y0, y1), 1600, 400)
        pv.Render(view)
        if os.environ.get("ICE_PICTURE"):   # the GUI's view as a picture too (a check without a screen)
            pv.SaveScreenshot(os.environ["ICE_PICTURE"], view, ImageResolution=[1600, 400], FontScaling="Do not scale fonts")
        return
    from paraview import servermanager
    from vtkmodules.numpy_interface import dataset_adapter as dsa
    label = pv.Text()   # says where a zoom is
    shown = pv.Show(label, view)
    shown.WindowLocation = "Lower Left Corner"
    shown.Color = [0, 0, 0]
    shown.FontSize = 18
    try:
        chosen = wc.pick_times(times, a.tau)
    except ValueError as e:
        ap.error("argument --tau: %s" % e)
    for t in chosen:
        view.ViewTime = t
        particles.UpdatePipeline(t)
        x0, x1, y0, y1 = particles.GetDataInformation().GetBounds()[:4]
        shots = [("", (x0, x1, y0, y1), builtins.max(240, a.width // 5))]
        leaf = list(dsa.WrapDataObject(servermanager.Fetch(particles)))[0]
        x = leaf.Points
        cx = float(x[int(leaf.PointData["sxx_E"].argmax())][0])
        cx = builtins.min(builtins.max(cx, x0 + a.zoom / 2), x1 - a.zoom / 2)
        band = x[abs(x[:, 0] - cx) < a.zoom / 2][:, 1]
        shots.append(("_zoom", (cx - a.zoom / 2, cx + a.zoom / 2, float(band.min()) - 0.2, float(band.max()) + 0.2),
                      builtins.max(240, a.width // 3)))
        label.Text = "zoom: x = %.1f-%.1f m, around the largest tension (scales equal in x and y)" % (
            cx - a.zoom / 2, cx + a.zoom / 2)
        for suffix, bounds, height in shots:
            view.ViewSize = [a.width, height]
            frame_camera(view, bounds, a.width, height, margin=1.1 if suffix == "" else 1.0)
            shown.Visibility = 1 if suffix else 0
            out = os.path.join(a.out or a.run, "paraview_tau%.2f%s.png" % (t, suffix))
            with ic.atomic(out) as tmp:
                if pv.SaveScreenshot(tmp, view, ImageResolution=[a.width, height], FontScaling="Do not scale fonts") is False:
                    raise OSError(errno.EIO, "ParaView could not save the picture")
            print("paraview-wave: %s" % out)
        messages.check(os.path.join(a.run, "run.pvd") + " at tau = %g" % t)


if __name__ == "__main__":
    ic.main(main)
elif os.environ.get("ICE_RUN"):   # paraview --script runs it under another name
    ic.main(main)
