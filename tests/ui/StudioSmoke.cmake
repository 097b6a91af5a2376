# Runs `origamic-studio --screenshot OUT` with no model argument under Xvfb: it must open the bundled
# bunny, make the card and write a real picture (a PNG of window size, not a blank one), exit 0, and
# print no VTK warning or error on the way (a normal start is silent).
file(REMOVE ${OUT})
get_filename_component(dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${dir})
set(ENV{QT_QPA_PLATFORM} xcb)
set(ENV{XDG_CONFIG_HOME} ${dir}/config)    # fresh settings: no recovery prompt, default window state
set(ENV{XDG_DATA_HOME} ${dir}/data)
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${STUDIO} --language en --screenshot ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "origamic-studio exited with ${rc}\n${out}\n${err}")
endif()
if(err MATCHES "vtkInteractionStyle|WARN\\||ERR\\||Warning: In |ERROR: In ")  # VTK logs either way
  message(FATAL_ERROR "origamic-studio printed VTK diagnostics on stderr:\n${err}")
endif()
if(NOT EXISTS ${OUT})
  message(FATAL_ERROR "origamic-studio wrote no screenshot at ${OUT}")
endif()
file(SIZE ${OUT} size)
if(size LESS 40000)  # a blank 1400x900 window compresses to a few kB; the real one is hundreds of kB
  message(FATAL_ERROR "the screenshot is ${size} bytes: the window looks empty")
endif()
file(READ ${OUT} header LIMIT 24 HEX)
string(SUBSTRING ${header} 32 8 w)  # the IHDR chunk's width and height, big-endian
string(SUBSTRING ${header} 40 8 h)
math(EXPR width "0x${w}" OUTPUT_FORMAT DECIMAL)
math(EXPR height "0x${h}" OUTPUT_FORMAT DECIMAL)
if(width LESS 800 OR height LESS 500)
  message(FATAL_ERROR "the screenshot is ${width}x${height}: not the main window")
endif()
message(STATUS "screenshot ${OUT}: ${width}x${height}, ${size} bytes")
