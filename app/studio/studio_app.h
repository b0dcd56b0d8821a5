#pragma once
// The studio's whole run: parse its own options, set up the OpenGL format and QApplication,
// open the project (the one named, else the last one, else the bundled demo), and run the
// window or the automation. main.cpp only calls this.

namespace styleirl::studio {

int run_studio(int argc, char** argv);
// The OpenGL format the viewport needs (3.3 core, depth, stencil, no multisampling); set as the
// default before QApplication is made.
void set_default_gl_format();

}  // namespace styleirl::studio
