#pragma once
// Explicit confirmations (robot motion, deleting captures). Everything that needs the user's Yes
// asks through confirm(); the screenshot tour and the GUI tests install a handler that answers
// for them (and records the question), so no code path can move the robot without passing here.
#include <QString>
#include <functional>

class QWidget;

namespace stria::gui {

using ConfirmationHandler = std::function<bool(const QString& title, const QString& text)>;

// Asks with a Yes/No message box, or the installed handler.
bool confirm(QWidget* parent, const QString& title, const QString& text);
// Replaces the message box (nullptr restores it). Returns the previous handler.
ConfirmationHandler setConfirmationHandler(ConfirmationHandler handler);

}  // namespace stria::gui
