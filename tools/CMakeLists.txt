# Programs that build the scenes/ folder and other data (see scenes/README.md).
add_subdirectory(scenegen)
add_subdirectory(check_outlines)
