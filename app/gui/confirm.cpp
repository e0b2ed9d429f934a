#include "app/gui/confirm.h"

#include <QMessageBox>

namespace stria::gui {
namespace {
ConfirmationHandler& handler() {
  static ConfirmationHandler h;
  return h;
}
}  // namespace

bool confirm(QWidget* parent, const QString& title, const QString& text) {
  if (handler()) return handler()(title, text);
  return QMessageBox::question(parent, title, text, QMessageBox::Yes | QMessageBox::No,
                               QMessageBox::No) == QMessageBox::Yes;
}

ConfirmationHandler setConfirmationHandler(ConfirmationHandler h) {
  ConfirmationHandler old = std::move(handler());
  handler() = std::move(h);
  return old;
}

}  // namespace stria::gui
