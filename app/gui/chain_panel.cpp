#include "app/gui/chain_panel.h"

#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace stria::gui {

namespace {

// "2026-12-21T18:40:05Z" -> "2026-12-21 18:40 UTC"
QString when(const std::string& iso) {
  if (iso.empty()) return {};
  QString s = QString::fromStdString(iso);
  s.replace('T', ' ').remove('Z');
  return s.left(16) + " UTC";
}

QString stateColour(ops::StepState s) {
  switch (s) {
    case ops::StepState::Done:
      return "#1b7f3b";
    case ops::StepState::Stale:
      return "#b35c00";
    case ops::StepState::Failed:
      return "#b00020";
    case ops::StepState::Unknown:
      return "#5f6b7a";
    case ops::StepState::NotDone:
      break;
  }
  return "#5f6b7a";
}

const char* const kSteps[] = {"camera", "laser_planes", "handeye_tool", "scan", "locate", "move"};

}  // namespace

QString ChainPanel::stepTitle(const QString& step) {
  if (step == "camera") return tr("Camera");
  if (step == "laser_planes") return tr("Laser planes");
  if (step == "handeye_tool") return tr("Hand-eye + tool");
  if (step == "scan") return tr("Scan");
  if (step == "locate") return tr("Locate");
  if (step == "move") return tr("Move");
  return step;
}

QString ChainPanel::sectionTitle(const QString& section) {
  if (section == "camera") return tr("camera section");
  if (section == "galvo") return tr("galvo section");
  if (section == "laser") return tr("laser section");
  if (section == "handeye") return tr("hand-eye section");
  if (section == "tool") return tr("tool section");
  return section;
}

QString ChainPanel::stateText(ops::StepState s) {
  switch (s) {
    case ops::StepState::NotDone:
      return tr("Not done");
    case ops::StepState::Done:
      return tr("Done");
    case ops::StepState::Stale:
      return tr("Stale");
    case ops::StepState::Failed:
      return tr("Failed");
    case ops::StepState::Unknown:
      return tr("Unknown provenance");
  }
  return {};
}

QString ChainPanel::sectionReason(const ops::SectionStatus& s,
                                  const std::vector<ops::SectionStatus>& all) {
  if (s.state == ops::StepState::Unknown)
    return tr("%1: unknown provenance (written before Stria recorded what it was computed from)")
        .arg(sectionTitle(QString::fromStdString(s.name)));
  if (s.state != ops::StepState::Stale) return {};
  const QString self = sectionTitle(QString::fromStdString(s.name));
  for (const auto& in : s.recorded_inputs) {
    const ops::SectionStatus* now = nullptr;
    for (const auto& o : all)
      if (o.name == in.section) now = &o;
    const QString input = sectionTitle(QString::fromStdString(in.section));
    if (!now || now->hash.empty())
      return tr("%1: the %2 was removed since it was computed").arg(self, input);
    if (now->hash != in.hash)
      return tr("%1: the %2 changed since it was computed (hash %3, now %4)")
          .arg(self, input, QString::fromStdString(in.hash), QString::fromStdString(now->hash));
    if (now->state == ops::StepState::Stale)
      return tr("%1: the %2 it was computed from is stale").arg(self, input);
  }
  return QString::fromStdString(s.reason);
}

ChainPanel::ChainPanel(Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench) {
  setObjectName("ChainPanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->setSpacing(4);
  summary_ = new QLabel(this);
  summary_->setObjectName("chainSummary");
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  int index = 1;
  for (const char* name : kSteps) {
    Row row;
    row.name = name;
    row.index = index++;
    row.frame = new QFrame(this);
    row.frame->setObjectName(QString("chainStep_%1").arg(name));
    row.frame->setFrameShape(QFrame::StyledPanel);
    // Title, state and button on one line; the wrapped detail and dependencies below, full width
    // (a vertical box gives wrapped labels the height their text needs).
    auto* box = new QVBoxLayout(row.frame);
    box->setContentsMargins(6, 4, 6, 4);
    box->setSpacing(1);
    auto* top = new QHBoxLayout;
    top->setSpacing(8);
    row.title = new QLabel(row.frame);
    QFont bold = row.title->font();
    bold.setBold(true);
    row.title->setFont(bold);
    row.state = new QLabel(row.frame);
    row.state->setObjectName(QString("chainState_%1").arg(name));
    row.detail = new QLabel(row.frame);
    row.detail->setObjectName(QString("chainDetail_%1").arg(name));
    row.detail->setWordWrap(true);
    row.detail->setTextInteractionFlags(Qt::TextSelectableByMouse);
    row.needs = new QLabel(row.frame);
    row.needs->setWordWrap(true);
    row.needs->setStyleSheet("color: #5f6b7a;");
    const QString step = name;
    if (step == "scan")
      row.button = new QPushButton(tr("Scan..."), row.frame);
    else if (step == "locate")
      row.button = new QPushButton(tr("Locate"), row.frame);
    else if (step == "move")
      row.button = new QPushButton(tr("Move..."), row.frame);
    else
      row.button = new QPushButton(tr("Calibrate..."), row.frame);
    row.button->setObjectName(QString("chainButton_%1").arg(name));
    connect(row.button, &QPushButton::clicked, this, [this, step] { emit stepRequested(step); });
    top->addWidget(row.title, 1);
    top->addWidget(row.state);
    top->addWidget(row.button);
    box->addLayout(top);
    box->addWidget(row.detail);
    box->addWidget(row.needs);
    layout->addWidget(row.frame);
    rows_.push_back(row);
  }
  layout->addStretch(1);
  connect(&workbench_, &Workbench::calibrationChanged, this, &ChainPanel::refresh);
  connect(&workbench_, &Workbench::projectChanged, this, &ChainPanel::refresh);
  connect(&workbench_, &Workbench::targetsChanged, this, &ChainPanel::refresh);
  connect(&workbench_, &Workbench::cloudChanged, this, [this] {
    held_.cloud_at = workbench_.cloud() ? utcNowIso8601() : std::string();
    refresh();
  });
  refresh();
}

void ChainPanel::noteTargetLocated() {
  held_.target_at = utcNowIso8601();
  refresh();
}

QString ChainPanel::detailText(const ops::StepStatus& s) const {
  QStringList parts;
  if (s.state == ops::StepState::Done || s.state == ops::StepState::Stale ||
      s.state == ops::StepState::Unknown) {
    if (!s.computed_at.empty()) parts << when(s.computed_at);
    if (s.figure_name == "rms_px")
      parts << tr("RMS %1 px").arg(number(s.figure, 3));
    else if (s.figure_name == "rms_mm" || s.figure_name == "rms_trans_mm")
      parts << tr("RMS %1 mm").arg(number(s.figure, 3));
    if (s.name == "laser_planes")
      parts << (s.detail == "laser" ? tr("fixed laser") : tr("galvo"));
    else if (!s.detail.empty())
      parts << QString::fromStdString(s.detail);
  }
  QString text = parts.join(" · ");
  QStringList reasons;
  if (s.state == ops::StepState::Failed) {
    reasons << tr("The calibration file cannot be read: %1").arg(QString::fromStdString(s.reason));
  } else if (s.state == ops::StepState::Stale && s.sections.empty()) {
    const bool from_stale = s.reason.find("is stale") != std::string::npos;
    if (s.name == "scan")
      reasons << (from_stale ? tr("The calibration it was triangulated with is stale")
                             : tr("The newest cloud is older than the calibration it needs"));
    else
      reasons << (from_stale ? tr("The scan it was located in is stale")
                             : tr("The target is older than the newest cloud"));
  } else {
    std::vector<ops::SectionStatus> all =
        ops::sectionStatuses(workbench_.calibration().value_or(RigCalibration{}));
    for (const auto& sec : s.sections) {
      const QString r = sectionReason(sec, all);
      if (!r.isEmpty()) reasons << r;
    }
  }
  if (s.state == ops::StepState::NotDone) {
    if (s.name == "handeye_tool" && !s.sections.empty())
      reasons << tr("Solved without a tool frame: give the board mount drawing");
    else if (s.name == "scan")
      reasons << tr("No cloud yet");
    else if (s.name == "locate")
      reasons << tr("No target located yet");
    else if (s.name == "move")
      reasons << tr("Moves are not recorded; the robot panel moves to the target");
  }
  if (!reasons.isEmpty()) text += (text.isEmpty() ? "" : "\n") + reasons.join("\n");
  return text;
}

void ChainPanel::refresh() {
  status_ = ops::chainStatus(workbench_.calibration(), workbench_.sessionDir(), held_);
  int done = 0;
  for (Row& row : rows_) {
    const ops::StepStatus* s = status_.step(row.name.toStdString());
    if (!s) continue;
    if (s->state == ops::StepState::Done || s->state == ops::StepState::Unknown) ++done;
    const bool next = row.name.toStdString() == status_.next;
    row.state->setText(
        QString("<b style='color:%1'>%2</b>").arg(stateColour(s->state), stateText(s->state)));
    row.detail->setText(detailText(*s));
    row.detail->setVisible(!row.detail->text().isEmpty());
    QStringList needs;
    for (const auto& in : s->inputs) needs << stepTitle(QString::fromStdString(in));
    row.needs->setText(needs.isEmpty() ? tr("First step") : tr("Needs: %1").arg(needs.join(", ")));
    row.button->setEnabled(s->ready);
    row.button->setToolTip(s->ready ? QString() : tr("Needs %1 first").arg(needs.join(", ")));
    row.frame->setStyleSheet(
        next ? QString("QFrame#%1 { background: #e8f1fd; border: 2px solid #2a6fd1; "
                       "border-radius: 4px; }")
                   .arg(row.frame->objectName())
             : QString());
    row.title->setText(QString("%1. %2%3")
                           .arg(row.index)
                           .arg(next ? tr("Next: ") : QString(), stepTitle(row.name)));
    QFont f = row.button->font();
    f.setBold(next);
    row.button->setFont(f);
  }
  summary_->setText(status_.next.empty()
                        ? tr("The chain is complete.")
                        : tr("%1 of %2 steps done. Next: %3")
                              .arg(done)
                              .arg(rows_.size())
                              .arg(stepTitle(QString::fromStdString(status_.next))));
}

QPushButton* ChainPanel::button(const QString& step) const {
  for (const Row& r : rows_)
    if (r.name == step) return r.button;
  return nullptr;
}

QLabel* ChainPanel::stateLabel(const QString& step) const {
  for (const Row& r : rows_)
    if (r.name == step) return r.state;
  return nullptr;
}

QLabel* ChainPanel::detailLabel(const QString& step) const {
  for (const Row& r : rows_)
    if (r.name == step) return r.detail;
  return nullptr;
}

QString ChainPanel::highlightedStep() const { return QString::fromStdString(status_.next); }

}  // namespace stria::gui
