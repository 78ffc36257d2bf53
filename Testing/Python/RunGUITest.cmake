# Runs a paraview --script test under a virtual X server and fails unless the script wrote "OK"
# to RESULT (the GUI exits 0 whatever the script does). ParaView starts with settings of its own
# in OUTPUT/config (XDG_CONFIG_HOME), so the user's settings and remembered plugins stay out, and
# with its first-start welcome dialog switched off: that modal dialog waits for a click, which
# would hang a --script run.
#   cmake -DXVFB_RUN=... -DPARAVIEW=... -DPARAVIEW_VERSION=5.11.0 -DSCRIPT=... -DRESULT=...
#         -DOUTPUT=... -P RunGUITest.cmake
file(REMOVE "${RESULT}")
file(REMOVE_RECURSE "${OUTPUT}/config")
file(WRITE "${OUTPUT}/config/ParaView/ParaView${PARAVIEW_VERSION}.ini"
  "[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
set(ENV{XDG_CONFIG_HOME} "${OUTPUT}/config")
execute_process(
  COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x1024x24" "${PARAVIEW}" "--script=${SCRIPT}" --exit
  RESULT_VARIABLE status
  TIMEOUT 300)
if(NOT EXISTS "${RESULT}")
  message(FATAL_ERROR "paraview (status ${status}) did not finish ${SCRIPT}")
endif()
file(READ "${RESULT}" outcome)
if(NOT outcome STREQUAL "OK")
  message(FATAL_ERROR "GUI test failed:\n${outcome}")
endif()
message(STATUS "GUI test passed; screenshots in ${OUTPUT}")
