// createApp (see options.h), on its own so that the programs that only parse a command line
// (asst4-compare) do not link the App, and with it OpenGL.
#include <iostream>

#include "app/files/fileio.h"
#include "session/options.h"
#include "session/posefile.h"

int createApp(const CommonOptions& options, std::ostream& out, const std::string& program, std::unique_ptr<App>& app) {
  if (!options.stateOut.empty()) {
    try {
      checkWritableDestination(options.stateOut);
    } catch (const std::runtime_error& e) {
      std::cerr << program << ": --state-out: " << e.what() << '\n';
      return 2;
    }
  }
  try {
    app = std::make_unique<App>(options.app, out);
    if (!options.pose.empty()) loadPoseFile(*app, options.pose);
    app->clearHistory();  // the loaded pose is where undo stops
  } catch (const PoseError& e) {
    std::cerr << program << ": " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << '\n';
    return 1;
  }
  return 0;
}
