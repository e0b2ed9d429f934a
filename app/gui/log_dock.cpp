#include "app/gui/log_dock.h"

#include <QComboBox>
#include <QDateTime>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace stria::gui {
namespace {
QString levelName(LogLevel level) {
  switch (level) {
    case LogLevel::Debug:
      return LogView::tr("debug");
    case LogLevel::Info:
      return LogView::tr("info");
    case LogLevel::Warning:
      return LogView::tr("warning");
    case LogLevel::Error:
      return LogView::tr("error");
  }
  return {};
}
}  // namespace

LogView::LogView(Workbench& workbench, QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Show:"), this));
  level_ = new QComboBox(this);
  level_->addItems(
      {tr("Debug and above"), tr("Info and above"), tr("Warnings and errors"), tr("Errors only")});
  level_->setCurrentIndex(1);
  bar->addWidget(level_);
  bar->addStretch();
  auto* clear = new QPushButton(tr("Clear"), this);
  bar->addWidget(clear);
  layout->addLayout(bar);
  view_ = new QPlainTextEdit(this);
  view_->setReadOnly(true);
  view_->setMaximumBlockCount(5000);
  layout->addWidget(view_);
  connect(level_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { refilter(); });
  connect(clear, &QPushButton::clicked, this, [this] {
    entries_.clear();
    view_->clear();
  });
  for (const auto& [level, line] : workbench.logHistory()) append(level, line);
  connect(&workbench, &Workbench::logMessage, this, &LogView::append);
}

void LogView::append(LogLevel level, const QString& text) {
  const QString line = QString("%1  %2  %3")
                           .arg(QDateTime::currentDateTime().toString("HH:mm:ss"))
                           .arg(levelName(level), -7)
                           .arg(text);
  entries_.push_back({level, line});
  if (static_cast<int>(level) >= level_->currentIndex()) {
    if (level == LogLevel::Error)
      view_->appendHtml("<span style='color:#c0392b'>" + line.toHtmlEscaped() + "</span>");
    else if (level == LogLevel::Warning)
      view_->appendHtml("<span style='color:#b9770e'>" + line.toHtmlEscaped() + "</span>");
    else
      view_->appendPlainText(line);
  }
}

void LogView::refilter() {
  view_->clear();
  for (const auto& e : entries_)
    if (static_cast<int>(e.level) >= level_->currentIndex()) view_->appendPlainText(e.line);
}

QString LogView::text() const { return view_->toPlainText(); }

}  // namespace stria::gui
