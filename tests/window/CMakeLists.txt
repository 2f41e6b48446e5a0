# The real window under Xvfb, driven with xdotool. Each test starts its own `xvfb-run -a` display;
# the scripts need only /usr/bin/python3's standard library. They never sleep a fixed time: each step
# waits for the window's own state (--state-file, driver.py), each wait up to 120 s, so TIMEOUT is
# only for a window that hangs. RUN_SERIAL: a loaded machine only makes them slower, but several
# software-rendered windows at once would make the suite take far longer.
set(ORIENTLAB_WINDOW_TESTS drag keys gimbal_demo screenshot parity no_display ui_scale failed_writes small_screen)
foreach(t ${ORIENTLAB_WINDOW_TESTS})
  add_test(NAME window.${t}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/window_test.py ${t} --orientlab $<TARGET_FILE:orientlab>)
  set_tests_properties(window.${t} PROPERTIES LABELS "window" TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endforeach()

# The lecture views and lecture mode.
foreach(t pagedown interpolation vtow allslides integration fixed_dt panelfocus integration_rate partial_frames partial_resize
          board_replay)
  add_test(NAME window.lecture_${t}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lecture_window_test.py ${t} --orientlab $<TARGET_FILE:orientlab>)
  set_tests_properties(window.lecture_${t} PROPERTIES LABELS "window" TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endforeach()

# The lecture hall: the arcball of each tile, in every tiled view.
add_test(NAME window.tile_arcball
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tile_arcball_window_test.py tile_arcball --orientlab $<TARGET_FILE:orientlab>)
set_tests_properties(window.tile_arcball PROPERTIES LABELS "window" TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
