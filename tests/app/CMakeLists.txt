# Command-line tests: the built binary run as a user would, exit codes, files, JSON.
penumbra_add_test(cli_test SOURCES cli_test.cpp
  LIBS penumbra_core nlohmann_json::nlohmann_json LABELS app)
add_dependencies(cli_test penumbra)
