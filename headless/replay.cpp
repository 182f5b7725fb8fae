// Replaying a script on the App (see replay.h).
#include "headless/replay.h"

#include <cmath>
#include <ostream>

#include "app.h"
#include "files/image.h"
#include "headless/offscreen.h"
#include "session/statejson.h"

namespace {

MouseButton toMouseButton(ScriptButton b) {
  switch (b) {
    case ScriptButton::Middle: return MouseButton::Middle;
    case ScriptButton::Right: return MouseButton::Right;
    case ScriptButton::Left: break;
  }
  return MouseButton::Left;
}

// Which buttons are down: `move` is a drag's motion (glutMotionFunc) while one is, and a passive
// motion (glutPassiveMotionFunc) while none is.
class ButtonState {
public:
  void set(ScriptButton b, bool pressed) { down_[static_cast<int>(b)] = pressed; }
  bool any() const { return down_[0] || down_[1] || down_[2]; }

private:
  bool down_[3] = {false, false, false};
};

// Replays one event; false if it quits (Esc).
bool replay(App& app, OffscreenContext& context, const ScriptEvent& e, ButtonState& buttons, std::ostream& log) {
  const MouseButton button = toMouseButton(e.button);
  switch (e.type) {
    case ScriptEventType::Key: {
      const bool quit = app.keyboard(e.key) == KeyAction::Quit;
      if (quit) return false;  // the window closes before the key is released
      app.keyboardUp(e.key);
      return true;
    }
    case ScriptEventType::KeyDown:
      return app.keyboard(e.key) != KeyAction::Quit;
    case ScriptEventType::KeyUp:
      app.keyboardUp(e.key);
      return true;
    case ScriptEventType::Click:
      buttons.set(e.button, true);
      app.mouse(button, true, e.x, e.y);
      buttons.set(e.button, false);
      app.mouse(button, false, e.x, e.y);
      return true;
    case ScriptEventType::Drag: {
      buttons.set(e.button, true);
      app.mouse(button, true, e.x, e.y);
      const double dx = static_cast<double>(e.x1) - e.x, dy = static_cast<double>(e.y1) - e.y;
      for (int i = 1; i <= e.steps; ++i) {
        const double t = static_cast<double>(i) / e.steps;
        app.motion(static_cast<int>(std::lround(e.x + dx * t)), static_cast<int>(std::lround(e.y + dy * t)));
      }
      buttons.set(e.button, false);
      app.mouse(button, false, e.x1, e.y1);
      return true;
    }
    case ScriptEventType::Down:
    case ScriptEventType::Up:
      buttons.set(e.button, e.type == ScriptEventType::Down);
      app.mouse(button, e.type == ScriptEventType::Down, e.x, e.y);
      return true;
    case ScriptEventType::Move:
      if (buttons.any()) app.motion(e.x, e.y);
      else app.passiveMotion(e.x, e.y);
      return true;
    case ScriptEventType::Resize:
      context.resize(e.width, e.height);
      app.reshape(e.width, e.height);
      return true;
    case ScriptEventType::Screenshot:
      app.saveScreenshot(e.path);
      log << "wrote " << e.path << '\n';
      return true;
    case ScriptEventType::State:
      writeFileAtomic(e.path, stateToJson(app));
      log << "wrote " << e.path << '\n';
      return true;
  }
  return true;
}

}  // namespace

size_t runScript(App& app, OffscreenContext& context, const std::vector<ScriptEvent>& events, std::ostream& log) {
  ButtonState buttons;
  for (size_t i = 0; i < events.size(); ++i) {
    const ScriptEvent& e = events[i];
    bool goOn = true;
    try {
      goOn = replay(app, context, e, buttons, log);
    } catch (const std::exception& error) {
      throw ReplayError(e.where() + ": " + error.what());
    }
    if (!goOn) {
      const size_t rest = events.size() - i - 1;
      log << e.where() << ": Esc closes the window";
      if (rest > 0) log << "; " << rest << (rest == 1 ? " event after it is" : " events after it are") << " not replayed";
      log << '\n';
      return i + 1;
    }
  }
  return events.size();
}
