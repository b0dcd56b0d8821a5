// styleirl-studio: the desktop authoring application (app/studio/studio_app.h).

#include "app/studio/studio_app.h"

int main(int argc, char** argv) { return styleirl::studio::run_studio(argc, argv); }
