#include "session/shell.h"

#include <ostream>
#include <stdexcept>

#include "glsupport.h"

template <typename Handler>
void Shell::run(const Handler& handler) {
  if (!app_) return;  // ended; a loop may still deliver this iteration's events
  if (failures_ == Failures::Throw) return handler();
  try {
    handler();
  } catch (const std::exception& e) {
    err_ << "error: " << e.what() << std::endl;
  }
  out_.flush();  // a pipe or the page's console sees the message now
}

void Shell::initGl(ShaderVariant variant) {
  vao_ = setUpGlewAndVertexArray(variant);
  app_->initGL();
}

void Shell::display() {
  run([&] { app_->display(); });
}

void Shell::reshape(int windowWidth, int windowHeight, int framebufferWidth, int framebufferHeight) {
  run([&] { app_->reshape(windowWidth, windowHeight, framebufferWidth, framebufferHeight); });
}

bool Shell::mouse(MouseButton button, bool pressed, int x, int y) {
  const int bit = 1 << static_cast<int>(button);
  if (!app_ || (!pressed && !(buttonsDown_ & bit))) return false;
  buttonsDown_ = pressed ? buttonsDown_ | bit : buttonsDown_ & ~bit;
  run([&] { app_->mouse(button, pressed, x, y); });
  return true;
}

void Shell::motion(int x, int y) {
  run([&] { app_->motion(x, y); });
}

void Shell::passiveMotion(int x, int y) {
  run([&] { app_->passiveMotion(x, y); });
}

bool Shell::key(unsigned char code) {
  bool quit = false;
  run([&] {
    const KeyAction action = app_->keyboard(code);
    quit = action == KeyAction::Quit;
    if (!quit) savedPoses_.run(action, *app_, out_);
  });
  return !quit;
}

void Shell::keyUp(unsigned char code) {
  run([&] { app_->keyboardUp(code); });
}

std::string Shell::title() const { return app_ ? app_->title() : std::string(); }

void Shell::end() {
  owned_.reset();
  app_ = nullptr;
  if (vao_) glDeleteVertexArrays(1, &vao_);
  vao_ = 0;
  buttonsDown_ = 0;
}
