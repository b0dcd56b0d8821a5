# styleirl_project: the `.styleirl` project file (docs/formats.md, styleirl-project/1) and what
# reads its contents against core. QtCore only (JSON, QSaveFile), no GUI: the studio and the
# command-line tool both link it.
add_library(styleirl_project STATIC
  learn_settings.cpp
  project_data.cpp
  project_file.cpp
  project_contents.cpp
  project_inspection.cpp
  project_exports.cpp
)
target_link_libraries(styleirl_project PUBLIC styleirl_core Qt6::Core)
styleirl_warnings(styleirl_project)
