# What the CTest scripts that build against an installed tree share (run_consumer.cmake,
# tests/ik/plugin/run_installed_plugin.cmake): a step that must succeed, and a file a document must show.

# Runs ARGN; fails the test with \p what, the exit code and both outputs unless it exits 0. Its standard
# output is left in step_output.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

# Fails the test unless the text of \p document contains the file \p shown verbatim (\p name in the message).
function(expect_shown_verbatim document shown name)
  file(READ "${document}" doc)
  file(READ "${shown}" text)
  string(FIND "${doc}" "${text}" at)
  if(at EQUAL -1)
    get_filename_component(doc_name "${document}" NAME)
    message(FATAL_ERROR "${doc_name} no longer shows ${name} verbatim")
  endif()
endfunction()
