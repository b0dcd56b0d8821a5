# The project file (QtCore only), linked by the CLI and the studio.
add_subdirectory(project)
add_subdirectory(cli)
add_subdirectory(import_helper)

# The desktop studio (issue 17): Qt Widgets on render/.
if(STYLEIRL_STUDIO)
  add_subdirectory(studio)
  # Input sources and the recording journal (issue 18), a library the studio links.
  add_subdirectory(studio/input)
endif()
