add_subdirectory(cli)
add_subdirectory(import_helper)
