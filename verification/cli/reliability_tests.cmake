# The reliability of the granrad program (docs/reliability.md): the corpus of malformed inputs,
# the valid edge cases and the all-or-nothing outputs, run against the built binary.
granrad_add_test(test_cli_reliability cli/reliability_test.cpp cli/reliability_corpus.cpp LABELS cli)
target_compile_definitions(test_cli_reliability PRIVATE GRANRAD_EXE="$<TARGET_FILE:granrad>")
add_dependencies(test_cli_reliability granrad)
