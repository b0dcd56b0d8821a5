add_subdirectory(cli)

# The desktop studio (issue 17): Qt Widgets on render/.
add_subdirectory(studio)
