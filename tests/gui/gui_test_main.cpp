// GoogleTest main for the GUI tests: one QApplication for the whole run, with the OpenGL format
// VTK's Qt widget needs set before it is created.
#include <gtest/gtest.h>

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("StriaTests");  // keeps the user's settings untouched
  QApplication::setApplicationName("stria-gui-tests");
  return RUN_ALL_TESTS();
}
