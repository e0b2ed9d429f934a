#pragma once
// The workbench's home: the calibration chain camera -> laser planes -> hand-eye + tool -> scan
// -> locate -> move, one row per step with its state (not done / done with its date and key
// figure / stale and why / failed / unknown provenance), what it depends on and a button that
// opens its wizard or runs it; the next step is highlighted. The state is ops::chainStatus, the
// same as `stria status`, for the workbench's calibration and session folder.
#include <QString>
#include <QWidget>
#include <vector>

#include "app/gui/workbench.h"
#include "core/ops/status.h"

class QFrame;
class QLabel;
class QPushButton;

namespace stria::gui {

class ChainPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ChainPanel(Workbench& workbench, QWidget* parent = nullptr);

  const ops::ChainStatus& status() const { return status_; }
  // The row's widgets by step name (camera, laser_planes, handeye_tool, scan, locate, move), for
  // tests and the tour.
  QPushButton* button(const QString& step) const;
  QLabel* stateLabel(const QString& step) const;
  QLabel* detailLabel(const QString& step) const;
  QString highlightedStep() const;  // the next step's name, "" when the chain is complete

  // A target located in the workbench (not saved in the session): the locate step is done.
  void noteTargetLocated();
  void refresh();

  // Text for people (translated), also for the move confirmation.
  static QString stepTitle(const QString& step);
  static QString sectionTitle(const QString& section);
  static QString stateText(ops::StepState state);
  // Why a section is stale / unknown, from its recorded inputs and the other sections' hashes.
  static QString sectionReason(const ops::SectionStatus& section,
                               const std::vector<ops::SectionStatus>& all);

 signals:
  // The row's button: open the step's wizard (or run it).
  void stepRequested(const QString& step);

 private:
  struct Row {
    QString name;
    int index = 0;  // 1-based, shown before the title
    QFrame* frame = nullptr;
    QLabel* title = nullptr;
    QLabel* state = nullptr;
    QLabel* detail = nullptr;
    QLabel* needs = nullptr;
    QPushButton* button = nullptr;
  };
  QString detailText(const ops::StepStatus& step) const;

  Workbench& workbench_;
  ops::ChainStatus status_;
  ops::HeldResults held_;
  std::vector<Row> rows_;
  QLabel* summary_ = nullptr;
};

}  // namespace stria::gui
