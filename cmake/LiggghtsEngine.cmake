# Locate the LIGGGHTS 3.8 engine sources and stage them, unmodified except for the patches in
# patches/, together with the package's styles in one folder where the engine's own style
# generator (Make.sh) registers them.
#
# In:  LIGGGHTS_SOURCE_DIR (cache, optional): a LIGGGHTS 3.8 src/ folder of the user's.
#      LIGGGHTS_CACHE_DIR (cache): where the Debian source tarball is kept between builds.
# Out: ICE_STAGE_DIR, ICE_ENGINE_SOURCES (engine .cpp files without main.cpp), ICE_MAIN_SOURCE.

set(LIGGGHTS_SOURCE_DIR "" CACHE PATH "LIGGGHTS 3.8 src/ folder (empty: fetch Debian's liggghts 3.8.0 source)")
if(DEFINED ENV{XDG_CACHE_HOME})
  set(_ice_default_cache "$ENV{XDG_CACHE_HOME}/liggghts-ice")
else()
  set(_ice_default_cache "$ENV{HOME}/.cache/liggghts-ice")
endif()
set(LIGGGHTS_CACHE_DIR "${_ice_default_cache}" CACHE PATH "Folder that keeps the downloaded LIGGGHTS source tarball")

if(LIGGGHTS_SOURCE_DIR)
  set(_ice_src "${LIGGGHTS_SOURCE_DIR}")
else()
  execute_process(
    COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/fetch-liggghts" "${LIGGGHTS_CACHE_DIR}"
    OUTPUT_VARIABLE _ice_tarball OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_VARIABLE _ice_fetch_err RESULT_VARIABLE _ice_fetch_rc)
  if(NOT _ice_fetch_rc EQUAL 0)
    message(FATAL_ERROR "Could not get the LIGGGHTS 3.8.0 source:\n${_ice_fetch_err}"
      "Either run scripts/setup and configure again, or pass -DLIGGGHTS_SOURCE_DIR=<your LIGGGHTS src/>.")
  endif()
  set(_ice_unpack "${CMAKE_BINARY_DIR}/liggghts-source")
  if(NOT EXISTS "${_ice_unpack}/LIGGGHTS-PUBLIC-3.8.0/src/lammps.h")
    file(MAKE_DIRECTORY "${_ice_unpack}")
    file(ARCHIVE_EXTRACT INPUT "${_ice_tarball}" DESTINATION "${_ice_unpack}")
  endif()
  set(_ice_src "${_ice_unpack}/LIGGGHTS-PUBLIC-3.8.0/src")
endif()

foreach(_f lammps.h main.cpp Make.sh version_liggghts.txt)
  if(NOT EXISTS "${_ice_src}/${_f}")
    message(FATAL_ERROR "LIGGGHTS_SOURCE_DIR='${_ice_src}' is not a LIGGGHTS src/ folder: "
      "it has no ${_f}. Pass the src/ folder of a LIGGGHTS 3.8 tree, or leave LIGGGHTS_SOURCE_DIR "
      "empty to use Debian's liggghts 3.8.0 source.")
  endif()
endforeach()
file(READ "${_ice_src}/version_liggghts.txt" _ice_version)
string(STRIP "${_ice_version}" _ice_version)
if(NOT _ice_version MATCHES "^3\\.8")
  message(FATAL_ERROR "LIGGGHTS_SOURCE_DIR='${_ice_src}' holds LIGGGHTS ${_ice_version}; "
    "this package needs LIGGGHTS 3.8.")
endif()
message(STATUS "LIGGGHTS ${_ice_version} source: ${_ice_src}")

# Stage the engine once per (source folder, patch set): copying again would touch every file and
# force a full rebuild.
set(ICE_STAGE_DIR "${CMAKE_BINARY_DIR}/stage")
file(GLOB _ice_patches CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/patches/*.patch")
list(SORT _ice_patches)
# an edited patch stages the engine again (the glob notices only added or removed files)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_ice_patches})
set(_ice_key "${_ice_src}")
foreach(_p ${_ice_patches})
  file(SHA256 "${_p}" _h)
  string(APPEND _ice_key ";${_h}")
endforeach()
set(_ice_stamp "${ICE_STAGE_DIR}/.staged-from")
set(_ice_old_key "")
if(EXISTS "${_ice_stamp}")
  file(READ "${_ice_stamp}" _ice_old_key)
endif()
if(NOT _ice_old_key STREQUAL _ice_key)
  message(STATUS "Staging the engine sources in ${ICE_STAGE_DIR}")
  file(REMOVE_RECURSE "${ICE_STAGE_DIR}")
  # sources, the style generator, and the version files it turns into version_liggghts.h
  file(GLOB _ice_engine_files LIST_DIRECTORIES false "${_ice_src}/*.cpp" "${_ice_src}/*.h" "${_ice_src}/Make.sh"
    "${_ice_src}/version_liggghts*.txt")
  file(COPY ${_ice_engine_files} DESTINATION "${ICE_STAGE_DIR}")
  find_program(PATCH_EXECUTABLE patch)
  if(NOT PATCH_EXECUTABLE)
    message(FATAL_ERROR "'patch' not found: run scripts/setup (Debian package 'patch').")
  endif()
  foreach(_p ${_ice_patches})
    execute_process(COMMAND "${PATCH_EXECUTABLE}" -p1 --forward --silent -i "${_p}"
      WORKING_DIRECTORY "${ICE_STAGE_DIR}" RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
    if(NOT _rc EQUAL 0)
      file(REMOVE_RECURSE "${ICE_STAGE_DIR}")
      message(FATAL_ERROR "Patch ${_p} does not apply to ${_ice_src}:\n${_out}")
    endif()
  endforeach()
  file(WRITE "${_ice_stamp}" "${_ice_key}")
endif()

file(GLOB ICE_ENGINE_SOURCES "${ICE_STAGE_DIR}/*.cpp")
set(ICE_MAIN_SOURCE "${ICE_STAGE_DIR}/main.cpp")
list(REMOVE_ITEM ICE_ENGINE_SOURCES "${ICE_MAIN_SOURCE}")

# The package's files join the stage; configure_file rewrites a copy only when it changed. A
# file the package no longer has leaves the stage (the names staged are kept in a manifest there),
# and the engine's list of sources, globbed from the stage, with it.
function(ice_stage_package_files out_sources)
  set(_staged "")
  set(_names "")
  foreach(_f ${ARGN})
    get_filename_component(_name "${_f}" NAME)
    list(APPEND _names "${_name}")
    configure_file("${_f}" "${ICE_STAGE_DIR}/${_name}" COPYONLY)
    if(_name MATCHES "\\.cpp$")
      list(APPEND _staged "${ICE_STAGE_DIR}/${_name}")
    endif()
  endforeach()
  set(_manifest "${ICE_STAGE_DIR}/.ice_package_files")
  set(_engine ${ICE_ENGINE_SOURCES})
  if(EXISTS "${_manifest}")
    file(STRINGS "${_manifest}" _before)
    foreach(_name ${_before})
      if(NOT _name IN_LIST _names)
        file(REMOVE "${ICE_STAGE_DIR}/${_name}")
        list(REMOVE_ITEM _engine "${ICE_STAGE_DIR}/${_name}")
      endif()
    endforeach()
  endif()
  string(REPLACE ";" "\n" _list "${_names}")
  file(WRITE "${_manifest}" "${_list}\n")
  set(ICE_ENGINE_SOURCES ${_engine} PARENT_SCOPE)
  set(${out_sources} ${_staged} PARENT_SCOPE)
endfunction()

# The engine's generator writes style_*.h from the headers in the stage (only where they change).
function(ice_generate_styles)
  foreach(_what style models)
    execute_process(COMMAND sh Make.sh ${_what} WORKING_DIRECTORY "${ICE_STAGE_DIR}"
      RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_VARIABLE _err)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "sh Make.sh ${_what} failed in ${ICE_STAGE_DIR}:\n${_err}")
    endif()
  endforeach()
endfunction()
