# Headless Chromium loads the replay page of the tiny coupled run
# (tests/visual), drags the timeline, switches the field and checks that the
# frame changes; the screenshots stay in artifacts/.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(CHROMIUM_EXECUTABLE chromium)
if(NOT CHROMIUM_EXECUTABLE)
  message(WARNING "chromium not found: browser.replay fails (scripts/setup.sh installs it)")
  set(CHROMIUM_EXECUTABLE /usr/bin/chromium)
endif()
add_test(NAME browser.replay
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser_test.py
                 $<TARGET_FILE:heartloop> ${CMAKE_BINARY_DIR}/tests/visual/work/coupled
                 ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
set_tests_properties(browser.replay PROPERTIES FIXTURES_REQUIRED coupled_frames LABELS browser
                     ENVIRONMENT "CHROMIUM=${CHROMIUM_EXECUTABLE}" TIMEOUT 300)
