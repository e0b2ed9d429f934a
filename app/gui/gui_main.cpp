#include "app/gui/gui_main.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTimer>
#include <QTranslator>
#include <cstdio>

#include "app/gui/device_settings_dialog.h"
#include "app/gui/main_window.h"
#include "app/gui/tour.h"
#include "app/gui/workbench.h"
#include "core/sim/rig.h"

namespace stria::gui {

std::string installTranslation(const std::string& locale) {
  static QTranslator* translator = nullptr;
  // Qt's own strings (dialog buttons, file dialogs): Debian's qttranslations5-l10n.
  static QTranslator* qt_translator = nullptr;
  for (QTranslator** t : {&translator, &qt_translator})
    if (*t) {
      QCoreApplication::removeTranslator(*t);
      delete *t;
      *t = nullptr;
    }
  QString name = QString::fromStdString(locale);
  if (name.isEmpty()) name = QSettings().value("language").toString();
  if (name.isEmpty()) name = QLocale::system().name();
  if (name.startsWith("zh")) name = "zh_CN";
  if (name != "zh_CN") return "en";  // the source strings are English
  translator = new QTranslator;
  if (!translator->load(":/translations/stria_" + name + ".qm")) {
    delete translator;
    translator = nullptr;
    return "en";
  }
  QCoreApplication::installTranslator(translator);
  qt_translator = new QTranslator;
  if (qt_translator->load("qtbase_" + name, QLibraryInfo::location(QLibraryInfo::TranslationsPath)))
    QCoreApplication::installTranslator(qt_translator);
  else
    std::fprintf(stderr,
                 "stria: Qt's own %s translation (qtbase_%s.qm, Debian package "
                 "qttranslations5-l10n) not found; Qt's dialog buttons stay English\n",
                 name.toStdString().c_str(), name.toStdString().c_str());
  return name.toStdString();
}

int runGui(const GuiOptions& options) {
  // VTK's widget needs this format before the application object exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  static int argc = 1;
  static char name[] = "stria";
  static char* argv[] = {name, nullptr};
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Stria");
  QApplication::setApplicationName("stria");
  if (!options.language.empty())
    QSettings().setValue(
        "language", QString::fromStdString(options.language == "system" ? "" : options.language));
  installTranslation(options.language == "system" ? "" : options.language);

  Workbench workbench;
  try {
    const sim::Rig rig =
        options.rig.empty() ? sim::builtinPaperRig() : sim::loadRigByName(options.rig);
    // The tour always runs on the virtual rig; otherwise the devices chosen last time.
    if (options.tour_dir.empty())
      useRememberedDevices(workbench, rig);
    else
      workbench.useVirtualRig(rig);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stria gui: %s\n", e.what());
    return 1;
  }
  std::filesystem::path session = options.session;
  if (session.empty() && options.project.empty())
    session = std::filesystem::path(QDir::homePath().toStdString()) / "Stria" / "sessions" /
              QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss").toStdString();
  if (!options.tour_dir.empty()) session = std::filesystem::path(options.tour_dir) / "session";
  if (!session.empty()) {
    workbench.setSessionDir(session);
    workbench.setCalibrationFile(session / "calibration.yaml");
  }

  QPointer<MainWindow> window;
  std::function<void()> build = [&] {
    window = new MainWindow(workbench);
    window->setAttribute(Qt::WA_DeleteOnClose);
    QObject::connect(window, &MainWindow::languageChangeRequested, &app,
                     [&](const QString& locale) {
                       QSettings().setValue("language", locale);
                       installTranslation(locale.toStdString());
                       // Rebuild the window in the new language; the workbench keeps the state.
                       QTimer::singleShot(0, &app, [&] {
                         MainWindow* old = window;
                         old->setAttribute(Qt::WA_DeleteOnClose, false);
                         const QByteArray geometry = old->saveGeometry(), state = old->saveState();
                         old->hide();
                         old->deleteLater();
                         build();
                         window->restoreGeometry(geometry);
                         window->restoreState(state);
                         window->show();
                       });
                     });
  };
  build();
  if (!options.project.empty())
    window->openProjectFileForStartup(QString::fromStdString(options.project));
  window->show();
  if (!options.tour_dir.empty()) {
    auto* tour = new Tour(workbench, *window, QString::fromStdString(options.tour_dir), &app);
    QObject::connect(tour, &Tour::finished, &app, [&app](bool ok) { app.exit(ok ? 0 : 1); });
    QTimer::singleShot(500, tour, &Tour::start);
  }
  return app.exec();
}

}  // namespace stria::gui
