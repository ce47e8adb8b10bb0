# Layering check: every #include in solver/, render/ and app/ (.h, .cc, .h.in)
# must respect the boundaries in the table below.
#   cmake -DSOURCE_DIR=/path/to/heartloop -P tests/layering.cmake
# prints one line per offending include,
#   FILE:LINE: includes X (RULE)
# and fails if there is any.  Registered as the ctest `layering`; the ctest
# `layering.fails_on_violation` runs it with -DWRITE_FIXTURE=ON on a tiny tree
# of known violations (see "Fixture" below).
cmake_minimum_required(VERSION 3.13)

set(LAYERING_RULES "")
function(layering_rule text files except checked allowed kinds)
  if(NOT ARGC EQUAL 6 OR NOT kinds MATCHES "^(quoted|any)$")
    message(FATAL_ERROR "layering_rule(${ARGV}): want 6 arguments, KINDS quoted or any")
  endif()
  list(LENGTH LAYERING_RULES i)
  foreach(field text files except checked allowed kinds)
    set(LAYERING_${i}_${field} "${${field}}" PARENT_SCOPE)
  endforeach()
  set(LAYERING_RULES ${LAYERING_RULES} ${i} PARENT_SCOPE)
endfunction()

# ===========================================================================
# RULES (amend here).  A scanned file whose root-relative path matches FILES
# and not EXCEPT may include a path matching CHECKED only if it also matches
# ALLOWED.
#   - Regexes are CMake regexes on root-relative paths ("solver/io/x.h"); write
#     a literal dot as [.].  EXCEPT "" = no exception; ALLOWED "" = nothing
#     matching CHECKED is allowed.
#   - KINDS  quoted: #include "..." only;  any: also #include <...>.
#   - A quoted include found next to the including file is resolved relative
#     to it first, as the compiler does, so "../x.h" cannot dodge a rule.
#   - Each include is reported once, against the first rule (top down) it breaks.
# ===========================================================================
# RULE (printed)                                                                     FILES                    EXCEPT                            CHECKED                                             ALLOWED                                          KINDS
# --- layers: solver < render < app -------------------------------------------------
layering_rule("solver/** never includes app/** or render/**"                          "^solver/"               ""                                "^(app|render)/"                                    ""                                               quoted)
layering_rule("render/** never includes solver/** or app/**"                          "^render/"               ""                                "^(solver|app)/"                                    ""                                               quoted)
# --- render: core and compare are pure (render/backends holds GL, OSMesa, imgui, png)
layering_rule("render/core/** includes only render/core/**"                           "^render/core/"          ""                                "."                                                 "^render/core/"                                  quoted)
layering_rule("render/compare/** includes only render/core/** and its own files"      "^render/compare/"       ""                                "."                                                 "^render/(core|compare)/"                        quoted)
layering_rule("render/core, render/compare: no GL, OSMesa, imgui or png headers"      "^render/(core|compare)/" ""                               "(^|/)GL/|osmesa|OSMesa|imgui|(^|/)png[.]h$|(^|/)libpng/" ""                                         any)
# --- app rooms, one way: scene < outputs < run, outputs < replay; commands < main.cc
layering_rule("app/scene/** includes from app/ only app/scene, app/exit_codes.h"      "^app/scene/"            ""                                "^app/"                                             "^app/(scene/|exit_codes[.]h$)"                  quoted)
layering_rule("app/outputs/** includes from app/ only outputs, scene, exit_codes.h"   "^app/outputs/"          ""                                "^app/"                                             "^app/(outputs/|scene/|exit_codes[.]h$)"         quoted)
layering_rule("app/run/** includes from app/ only run, outputs, scene, exit_codes.h"  "^app/run/"              ""                                "^app/"                                             "^app/(run/|outputs/|scene/|exit_codes[.]h$)"    quoted)
layering_rule("app/replay/** includes from app/ only replay, outputs, scene, exit_codes.h" "^app/replay/"     ""                                "^app/"                                             "^app/(replay/|outputs/|scene/|exit_codes[.]h$)" quoted)
layering_rule("app/commands/** never includes app/main.cc"                            "^app/commands/"         ""                                "^app/main[.]cc$"                                   ""                                               quoted)
layering_rule("app/exit_codes.h, app/version.h.in include nothing from app/"          "^app/(exit_codes[.]h|version[.]h[.]in)$" ""              "^app/"                                             ""                                               quoted)
#   app/main.cc: anything.  (app/replay/ covers the generated app/replay/replay_page.h.)
# --- solver modules (folders of solver/) --------------------------------------------
layering_rule("solver/core/** includes from solver/ only core, io"                    "^solver/core/"          ""                                "^solver/"                                          "^solver/(core|io)/"                             quoted)
#   solver/io included nothing from solver/core when this was written: none allowed.
layering_rule("solver/io/** includes from solver/ only io"                            "^solver/io/"            ""                                "^solver/"                                          "^solver/io/"                                    quoted)
layering_rule("solver/numerics/** includes from solver/ only numerics, core"          "^solver/numerics/"      ""                                "^solver/"                                          "^solver/(numerics|core)/"                       quoted)
layering_rule("solver/coupling/** is included only by solver/coupling, solver/verification" "^solver/"        "^solver/(coupling|verification)/" "^solver/coupling/"                               ""                                               quoted)
#   solver/verification: anything in solver/.  Other modules: only the rules above.
# ===========================================================================

if(NOT DEFINED SOURCE_DIR)
  message(FATAL_ERROR "usage: cmake -DSOURCE_DIR=<heartloop source tree> -P layering.cmake")
endif()
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)

# Fixture: a tiny tree with one of each kind of violation, plus includes that
# must pass (comment, allowed room, verification using coupling).
if(WRITE_FIXTURE)
  get_filename_component(name "${SOURCE_DIR}" NAME)
  if(NOT name MATCHES "layering_fixture$")
    message(FATAL_ERROR "WRITE_FIXTURE: SOURCE_DIR must end in layering_fixture (it is wiped): ${SOURCE_DIR}")
  endif()
  file(REMOVE_RECURSE "${SOURCE_DIR}")
  file(WRITE "${SOURCE_DIR}/app/main.cc" "#include \"app/commands/c.h\"\n")
  file(WRITE "${SOURCE_DIR}/app/commands/c.cc" "#include \"app/commands/c.h\"\n#include \"app/main.cc\"\n")
  file(WRITE "${SOURCE_DIR}/app/scene/s.h" "#include \"app/exit_codes.h\"\n  #  include \"app/run/r.h\"\n")
  file(WRITE "${SOURCE_DIR}/render/core/ok.h"
       "// #include \"solver/core/units.h\"\n#include \"render/core/figure.h\"\n#include <vector>\n")
  file(WRITE "${SOURCE_DIR}/render/core/x.h"
       "#include \"solver/core/units.h\"\n#include \"render/backends/png_file.h\"\n#include <GL/gl.h>\n"
       "#include \"../../solver/core/units.h\"\n")
  file(WRITE "${SOURCE_DIR}/solver/core/units.h" "#pragma once\n")
  file(WRITE "${SOURCE_DIR}/solver/ep/e.h" "#include \"solver/coupling/c.h\"\n")
  file(WRITE "${SOURCE_DIR}/solver/io/i.h" "#include \"solver/core/units.h\"\n")
  file(WRITE "${SOURCE_DIR}/solver/verification/v.h" "#include \"solver/coupling/c.h\"\n#include \"solver/ep/e.h\"\n")
endif()

set(files "")
foreach(top solver render app)
  file(GLOB_RECURSE found RELATIVE "${SOURCE_DIR}"
       "${SOURCE_DIR}/${top}/*.h" "${SOURCE_DIR}/${top}/*.cc" "${SOURCE_DIR}/${top}/*.h.in")
  list(APPEND files ${found})
endforeach()
list(SORT files)
list(LENGTH files file_count)
if(file_count EQUAL 0)
  message(FATAL_ERROR "layering: no .h/.cc/.h.in under ${SOURCE_DIR}/{solver,render,app}")
endif()

set(violations 0)
set(include_count 0)
foreach(file IN LISTS files)
  file(READ "${SOURCE_DIR}/${file}" content)
  if(NOT content MATCHES "#[ \t]*include")
    continue()
  endif()
  # One list element per line: neutralise the characters CMake lists treat
  # specially (only include paths are read, so the text may be mangled).
  string(REPLACE "\\" "/" content "${content}")
  string(REPLACE ";" "," content "${content}")
  string(REPLACE "[" "(" content "${content}")
  string(REPLACE "]" ")" content "${content}")
  string(REPLACE "\n" ";" lines "${content}")
  get_filename_component(dir "${file}" DIRECTORY)
  set(line_number 0)
  foreach(line IN LISTS lines)
    math(EXPR line_number "${line_number} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([\"<])([^\">]*)[\">]")
      continue()
    endif()
    set(kind "${CMAKE_MATCH_1}")
    set(written "${CMAKE_MATCH_2}")
    math(EXPR include_count "${include_count} + 1")
    if(kind STREQUAL "<")
      set(shown "<${written}>")
      set(target "${written}")
    else()
      set(shown "${written}")
      if(EXISTS "${SOURCE_DIR}/${dir}/${written}" AND NOT IS_DIRECTORY "${SOURCE_DIR}/${dir}/${written}")
        get_filename_component(absolute "${SOURCE_DIR}/${dir}/${written}" ABSOLUTE)
      else()
        get_filename_component(absolute "${written}" ABSOLUTE BASE_DIR "${SOURCE_DIR}")
      endif()
      file(RELATIVE_PATH target "${SOURCE_DIR}" "${absolute}")
    endif()
    foreach(i IN LISTS LAYERING_RULES)
      if(kind STREQUAL "<" AND NOT LAYERING_${i}_kinds STREQUAL "any")
        continue()
      endif()
      if(NOT file MATCHES "${LAYERING_${i}_files}")
        continue()
      endif()
      if(NOT LAYERING_${i}_except STREQUAL "" AND file MATCHES "${LAYERING_${i}_except}")
        continue()
      endif()
      if(NOT target MATCHES "${LAYERING_${i}_checked}")
        continue()
      endif()
      if(NOT LAYERING_${i}_allowed STREQUAL "" AND target MATCHES "${LAYERING_${i}_allowed}")
        continue()
      endif()
      message("${file}:${line_number}: includes ${shown} (${LAYERING_${i}_text})")
      math(EXPR violations "${violations} + 1")
      break()
    endforeach()
  endforeach()
endforeach()

if(violations GREATER 0)
  message(FATAL_ERROR "layering: ${violations} include(s) cross a forbidden boundary "
                      "(${file_count} files, ${include_count} includes; rules: tests/layering.cmake)")
endif()
message(STATUS "layering: ${file_count} files, ${include_count} includes, no violations")
