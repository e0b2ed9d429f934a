// GoogleTest main for the GUI tests: one QApplication for the whole run, with the OpenGL format
// VTK's Qt widget needs set before it is created.
#include <gtest/gtest.h>

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>
#include <cstdlib>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Every GUI test renders the virtual rig's live view on CI's 2 cores: keep it at 8 frames/s
  // (the workbench's own default is 30) unless a test or the caller asks otherwise.
  setenv("STRIA_LIVE_FPS", "8", 0);
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("StriaTests");  // keeps the user's settings untouched
  QApplication::setApplicationName("stria-gui-tests");
  return RUN_ALL_TESTS();
}
