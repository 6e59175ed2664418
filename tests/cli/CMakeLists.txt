# CLI tests are added in tests/cli/CMakeLists.txt
