# tests/deploy in CTest: the kustomizations rendered with kubectl (skipped,
# with the reason, where kubectl is not installed). The scale-out test runs
# from ./setup.sh test (it needs nginx and starts four servers).
add_test(NAME kustomize_render COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kustomize_test.sh)
set_tests_properties(kustomize_render PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
