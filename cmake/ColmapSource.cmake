# Obtains COLMAP 3.10's source, verifies it, and applies patches/*.patch.
#
# Sets COLMAP_PATCHED_SOURCE_DIR: a patched copy of COLMAP inside the build
# tree. The pristine source is never modified, and files are only rewritten
# when their content changes, so reconfiguring never triggers a rebuild of
# COLMAP's own libraries.

set(COLMAP_PINNED_VERSION "3.10")
set(COLMAP_TARBALL_SHA256
    "61850f323e201ab6a1abbfb0e4a8b3ba1c4cedbf55e0a5716bdea1df8ae1813a")
set(COLMAP_SOURCE_DIR "" CACHE PATH
    "An existing COLMAP 3.10 source tree (skips downloading).")
set(COLMAP_DOWNLOAD_CACHE "$ENV{HOME}/.cache/colmap-dvp/downloads" CACHE PATH
    "Where the COLMAP release tarball is kept between builds.")

set(_deps "${CMAKE_BINARY_DIR}/_deps")
set(_pristine "${_deps}/colmap-${COLMAP_PINNED_VERSION}-pristine")
set(COLMAP_PATCHED_SOURCE_DIR "${_deps}/colmap-src")
find_package(Git REQUIRED)
# The build tree may sit inside a git checkout (ours): keep git from finding
# it, or `git apply` would resolve the patch paths against that repository.
set(_git_apply "${CMAKE_COMMAND}" -E env "GIT_CEILING_DIRECTORIES=${_deps}"
    "${GIT_EXECUTABLE}" apply)

function(_dvp_check_colmap_version dir)
  if(NOT EXISTS "${dir}/CMakeLists.txt")
    message(FATAL_ERROR "${dir} is not a COLMAP source tree (no CMakeLists.txt).")
  endif()
  file(STRINGS "${dir}/CMakeLists.txt" _version_line
       REGEX "set\\(COLMAP_VERSION \"")
  if(NOT _version_line MATCHES "\"${COLMAP_PINNED_VERSION}(-dev)?\"")
    message(FATAL_ERROR "${dir} holds COLMAP '${_version_line}', but colmap-dvp "
                        "is pinned to ${COLMAP_PINNED_VERSION}.")
  endif()
endfunction()

# 1. The pristine source. COLMAP's own project() later overwrites the cache
# entry COLMAP_SOURCE_DIR with the patched copy, so remember what the user gave.
if(COLMAP_SOURCE_DIR AND NOT COLMAP_SOURCE_DIR STREQUAL COLMAP_PATCHED_SOURCE_DIR)
  set(DVP_GIVEN_COLMAP_SOURCE_DIR "${COLMAP_SOURCE_DIR}" CACHE INTERNAL "")
endif()
if(DVP_GIVEN_COLMAP_SOURCE_DIR)
  set(_pristine "${DVP_GIVEN_COLMAP_SOURCE_DIR}")
  message(STATUS "COLMAP source: ${_pristine} (given)")
elseif(NOT EXISTS "${_pristine}/CMakeLists.txt")
  set(_tarball "${COLMAP_DOWNLOAD_CACHE}/colmap_${COLMAP_PINNED_VERSION}.orig.tar.gz")
  if(NOT EXISTS "${_tarball}")
    execute_process(
      COMMAND bash "${CMAKE_CURRENT_LIST_DIR}/fetch_colmap_source.sh"
              "${COLMAP_DOWNLOAD_CACHE}"
      RESULT_VARIABLE _fetch_result)
  endif()
  if(EXISTS "${_tarball}")
    file(SHA256 "${_tarball}" _sha)
    if(NOT _sha STREQUAL COLMAP_TARBALL_SHA256)
      file(REMOVE "${_tarball}")
      message(FATAL_ERROR "${_tarball} has sha256 ${_sha}, expected "
                          "${COLMAP_TARBALL_SHA256}. It was removed; "
                          "configure again to download it anew.")
    endif()
    message(STATUS "COLMAP source: ${_tarball} (sha256 verified)")
    file(REMOVE_RECURSE "${_pristine}.tmp")
    file(ARCHIVE_EXTRACT INPUT "${_tarball}" DESTINATION "${_pristine}.tmp")
    file(GLOB _top "${_pristine}.tmp/*")
    file(RENAME "${_top}" "${_pristine}")
    file(REMOVE_RECURSE "${_pristine}.tmp")
  else()
    message(STATUS "COLMAP source: no tarball; cloning tag ${COLMAP_PINNED_VERSION}")
    file(REMOVE_RECURSE "${_pristine}.tmp")
    execute_process(
      COMMAND "${GIT_EXECUTABLE}" clone --depth 1 --branch ${COLMAP_PINNED_VERSION}
              https://github.com/colmap/colmap.git "${_pristine}.tmp"
      RESULT_VARIABLE _clone_result)
    if(NOT _clone_result EQUAL 0)
      message(FATAL_ERROR
        "Could not obtain COLMAP ${COLMAP_PINNED_VERSION}: no cached tarball in "
        "${COLMAP_DOWNLOAD_CACHE}, Debian's source archive did not answer, and "
        "git clone failed. Put colmap_3.10.orig.tar.gz there, or pass "
        "-DCOLMAP_SOURCE_DIR=<a COLMAP 3.10 tree>.")
    endif()
    file(RENAME "${_pristine}.tmp" "${_pristine}")
  endif()
endif()
_dvp_check_colmap_version("${_pristine}")

# 2. The working copy, made once.
if(NOT EXISTS "${COLMAP_PATCHED_SOURCE_DIR}/CMakeLists.txt")
  file(REMOVE_RECURSE "${COLMAP_PATCHED_SOURCE_DIR}")
  file(COPY "${_pristine}/" DESTINATION "${COLMAP_PATCHED_SOURCE_DIR}"
       PATTERN ".git" EXCLUDE)
endif()

# 3. Patches. Each is applied when it applies, skipped when it is already
# applied. When a patch changed since the tree was patched, the files the
# patches touch are restored from the pristine source and all are reapplied.
file(GLOB _patches "${CMAKE_CURRENT_LIST_DIR}/../patches/*.patch")
list(SORT _patches)
set(_stamp "${_deps}/colmap-patched-files.txt")

function(_dvp_apply_patches result_var)
  foreach(_patch IN LISTS _patches)
    execute_process(COMMAND ${_git_apply} --reverse --check "${_patch}"
                    WORKING_DIRECTORY "${COLMAP_PATCHED_SOURCE_DIR}"
                    RESULT_VARIABLE _applied OUTPUT_QUIET ERROR_QUIET)
    if(_applied EQUAL 0)
      continue()
    endif()
    execute_process(COMMAND ${_git_apply} "${_patch}"
                    WORKING_DIRECTORY "${COLMAP_PATCHED_SOURCE_DIR}"
                    RESULT_VARIABLE _rc ERROR_VARIABLE _err)
    if(NOT _rc EQUAL 0)
      set(${result_var} "${_patch}: ${_err}" PARENT_SCOPE)
      return()
    endif()
    get_filename_component(_name "${_patch}" NAME)
    message(STATUS "Applied patch ${_name}")
  endforeach()
  set(${result_var} "" PARENT_SCOPE)
endfunction()

set(_touched "")
foreach(_patch IN LISTS _patches)
  execute_process(COMMAND ${_git_apply} --numstat "${_patch}"
                  WORKING_DIRECTORY "${COLMAP_PATCHED_SOURCE_DIR}"
                  OUTPUT_VARIABLE _numstat)
  string(REGEX MATCHALL "[^\t\n]+\n" _lines "${_numstat}")
  foreach(_line IN LISTS _lines)
    string(STRIP "${_line}" _file)
    list(APPEND _touched "${_file}")
  endforeach()
endforeach()

_dvp_apply_patches(_failure)
if(_failure)
  set(_previous "")
  if(EXISTS "${_stamp}")
    file(STRINGS "${_stamp}" _previous)
  endif()
  foreach(_file IN LISTS _previous _touched)
    if(EXISTS "${_pristine}/${_file}")
      file(COPY_FILE "${_pristine}/${_file}" "${COLMAP_PATCHED_SOURCE_DIR}/${_file}"
           ONLY_IF_DIFFERENT)
    else()
      file(REMOVE "${COLMAP_PATCHED_SOURCE_DIR}/${_file}")
    endif()
  endforeach()
  _dvp_apply_patches(_failure)
  if(_failure)
    message(FATAL_ERROR "A patch does not apply to COLMAP ${COLMAP_PINNED_VERSION}: "
                        "${_failure}")
  endif()
endif()
list(REMOVE_DUPLICATES _touched)
string(REPLACE ";" "\n" _touched_lines "${_touched}")
file(WRITE "${_stamp}" "${_touched_lines}\n")
