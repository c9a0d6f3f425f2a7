# Every program the scripts and tests run comes from a bare Debian 12 or from a package
# scripts/setup installs (or one those depend on): a tool a developer's machine happens to have
# must not hide a missing install step (scripts/check-tools, docs/testing.md).
add_test(NAME system:tools_installed COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check-tools)
