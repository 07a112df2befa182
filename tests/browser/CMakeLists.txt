# The replay page (toolchain/view) in Debian's headless Chromium, label browser
# (README.md). Without chromium (or, for the SIL case, without the DDS build's
# syncarm-sil) a test is registered as a failing one that names what is missing;
# the scripts check three.js (npm ci), python3-pil and matplotlib at run time.
syncarm_tests_need(LABELS browser TARGETS syncarm-mc syncarm-sil syncarm-tap)
find_program(SYNCARM_CHROMIUM chromium)
set(syncarm_browser_missing
  "needs Debian's chromium, python3-pil and three.js (apt-get install chromium python3-pil npm; cd toolchain/view && npm ci: toolchain/bootstrap --browser), then re-configure")
foreach(case render end sil)
  set(tool syncarm-mc)
  set(flag --mc)
  if(case STREQUAL "sil")
    set(tool syncarm-sil)
    set(flag --sil)
  endif()
  if(CMAKE_CROSSCOMPILING)
    syncarm_unrunnable_test(browser.replay_${case}
      "the browser tests run host binaries: run them in the default preset" browser)
  elseif(NOT SYNCARM_CHROMIUM)
    syncarm_unrunnable_test(browser.replay_${case} "${syncarm_browser_missing}" browser)
  elseif(NOT TARGET ${tool})
    syncarm_unrunnable_test(browser.replay_${case}
      "needs ${tool} (the SIL needs Cyclone DDS: toolchain/bootstrap --dds, then re-configure)" browser)
  else()
    add_test(NAME browser.replay_${case}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.py
                     ${flag} $<TARGET_FILE:${tool}> --work ${CMAKE_CURRENT_BINARY_DIR}/replay_${case}
                     --case ${case})
    set_tests_properties(browser.replay_${case} PROPERTIES LABELS browser TIMEOUT 180)
  endif()
endforeach()

# The live page (toolchain/view/live.py + syncarm-tap) following a short SIL run.
if(CMAKE_CROSSCOMPILING)
  syncarm_unrunnable_test(browser.live_page
    "the browser tests run host binaries: run them in the default preset" browser)
elseif(NOT SYNCARM_CHROMIUM)
  syncarm_unrunnable_test(browser.live_page "${syncarm_browser_missing}" browser)
elseif(NOT TARGET syncarm-sil OR NOT TARGET syncarm-tap)
  syncarm_unrunnable_test(browser.live_page
    "needs syncarm-sil and syncarm-tap (Cyclone DDS: toolchain/bootstrap --dds, then re-configure)" browser)
else()
  add_test(NAME browser.live_page
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/live_page_test.py
                   --sil $<TARGET_FILE:syncarm-sil> --tap $<TARGET_FILE:syncarm-tap>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/live_page)
  set_tests_properties(browser.live_page PROPERTIES LABELS browser TIMEOUT 120)
endif()
