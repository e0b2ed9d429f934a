#pragma once
// `stria gui --tour DIR`: opens each main screen and wizard page on the virtual rig, performs its
// step (capture, solve, scan, locate, teach), and saves one PNG per screen to DIR. It drives the
// same slots the buttons call, answering confirmations itself, so it doubles as an end-to-end
// check of the workbench: it fails (exit 1) when a step does not reach its expected state.
#include <QObject>
#include <QString>
#include <functional>
#include <vector>

class QTimer;
class QWidget;

namespace stria::gui {

class MainWindow;
class Workbench;

class Tour : public QObject {
  Q_OBJECT
 public:
  Tour(Workbench& workbench, MainWindow& window, QString dir, QObject* parent = nullptr);
  ~Tour() override;

 public slots:
  void start();

 signals:
  void finished(bool ok);

 private:
  struct Step {
    QString name;                    // PNG file stem
    std::function<void()> action;    // started once
    std::function<bool()> done;      // polled until true
    std::function<QWidget*()> shot;  // what to photograph (default: the main window)
    int timeout_ms = 120000;
  };
  void buildSteps();
  void addWizardSteps(std::vector<Step>& steps);  // tour_wizards.cpp
  void next();
  void poll();
  void save(QWidget* widget, const QString& name);

  Workbench& workbench_;
  MainWindow& window_;
  QString dir_;
  std::vector<Step> steps_;
  size_t current_ = 0;
  qint64 step_started_ = 0;
  QTimer* timer_;
  bool failed_ = false;
  bool in_poll_ = false;
};

}  // namespace stria::gui
