# fuzz_dict_current: the committed fuzz/scene.dict equals what the schema gives.
execute_process(COMMAND ${GENERATOR} OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GENERATOR} failed: ${rc}")
endif()
file(READ ${EXPECTED} committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "fuzz/scene.dict is stale: regenerate it with\n  ${GENERATOR} > ${EXPECTED}")
endif()
