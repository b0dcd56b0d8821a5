add_subdirectory(cli)

# The desktop studio (issue 17): Qt Widgets on render/.
if(STYLEIRL_STUDIO)
  add_subdirectory(studio)
endif()
