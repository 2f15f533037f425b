# Web tests (label web): every lesson's page in headless Chromium, from tests/web/web_test.py.
#  web.<case>          every render case of tests/render/cases.txt (but those in not_on_web.txt):
#                      the page's frame against the case's llvmpipe golden
#  web.knob.<case>     a knob changed through the page's control (knobs.txt)
#  web.missing.<lesson> a file taken away: the lesson's one-line error on the page (missing.txt)
#  web.not_on_web.<case> what the web build cannot do fails in one line that says so
# The native build (OGL_HOST_BUILD) gives tools/imgdiff; Debian's python3 runs the driver.
find_program(OGL_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(OGL_CHROMIUM chromium REQUIRED)
set(web_driver ${OGL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web_test.py --web ${OGL_WEB_OUT}
    --golden ${CMAKE_SOURCE_DIR}/tests/golden --imgdiff ${OGL_HOST_BUILD}/tools/imgdiff
    --out ${CMAKE_BINARY_DIR}/tests/web/out)
get_property(web_lessons GLOBAL PROPERTY OGL_LESSONS)

function(read_lines file out)
  file(STRINGS ${file} lines ENCODING UTF-8)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  set(kept)
  foreach(line ${lines})
    if(NOT (line MATCHES "^#" OR line STREQUAL ""))
      list(APPEND kept "${line}")
    endif()
  endforeach()
  set(${out} "${kept}" PARENT_SCOPE)
endfunction()

# not_on_web.txt: <case> <what the lesson prints, in one line> — the cases the web cannot show.
read_lines(${CMAKE_CURRENT_SOURCE_DIR}/not_on_web.txt not_lines)
set(not_on_web)
foreach(line ${not_lines})
  string(REGEX MATCH "^[^ ]+" name "${line}")
  string(REGEX REPLACE "^[^ ]+ +" "" expected "${line}")
  list(APPEND not_on_web ${name})
  set(expected_${name} "${expected}")
endforeach()

# The cases whose frames take SwiftShader longest (lesson 18's fountains at 120 to 300 frames of
# 200 ms or more, lesson 17's 300 frames): 15 to 50 s each on 2 cores, together half the web
# tests' time. Label web-slow: scripts/test.sh leaves them out (ctest --preset web -L web-slow
# runs them); their lessons' default cases and --sim gpu stay in.
set(web_slow tutorial18_particles-whole tutorial18_particles-yard-depth-collide tutorial18_particles-sort-std
    tutorial18_particles-sort-none tutorial18_particles-yard-collide tutorial18_particles-animate
    tutorial18_particles-yard tutorial18_particles-systems2 tutorial18_particles-systems4-separate
    tutorial18_particles-systems2-separate tutorial17_rotations-facing)

read_lines(${CMAKE_SOURCE_DIR}/tests/render/cases.txt case_lines)
foreach(line ${case_lines})
  separate_arguments(parts UNIX_COMMAND "${line}")
  list(POP_FRONT parts name lesson)
  if(NOT lesson IN_LIST web_lessons)
    continue()  # misc05_picking is not in the web build (cmake/web.cmake)
  endif()
  if(name IN_LIST not_on_web)
    add_test(NAME web.not_on_web.${name} COMMAND ${web_driver} fails ${lesson} "${expected_${name}}" ${parts})
  else()
    set(deliberate 0)
    if(name STREQUAL "tutorial12_extensions-demo-errors")
      set(deliberate 3)  # the lesson's three GL_INVALID_ENUMs, which the browser reports too
    endif()
    add_test(NAME web.${name} COMMAND ${web_driver} --deliberate-gl-errors ${deliberate} golden ${name} ${lesson} ${parts})
    if(name IN_LIST web_slow)
      list(APPEND slow_tests web.${name})
    endif()
  endif()
endforeach()

# knobs.txt: <case> <lesson> <knob> <value> <base case> [flags...]
read_lines(${CMAKE_CURRENT_SOURCE_DIR}/knobs.txt knob_lines)
foreach(line ${knob_lines})
  separate_arguments(parts UNIX_COMMAND "${line}")
  list(GET parts 0 name)
  add_test(NAME web.knob.${name} COMMAND ${web_driver} knob ${parts})
endforeach()

# missing.txt: <lesson> <file>
read_lines(${CMAKE_CURRENT_SOURCE_DIR}/missing.txt missing_lines)
foreach(line ${missing_lines})
  separate_arguments(parts UNIX_COMMAND "${line}")
  list(GET parts 0 lesson)
  add_test(NAME web.missing.${lesson} COMMAND ${web_driver} missing ${parts})
endforeach()

get_property(web_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${web_tests} PROPERTIES LABELS web TIMEOUT 300)
set_tests_properties(${slow_tests} PROPERTIES LABELS "web;web-slow")
