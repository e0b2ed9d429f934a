#include "app/gui/project_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <stdexcept>

#include "core/io/atomic_write.h"

namespace stria::gui {
namespace {
constexpr int kProjectFormatVersion = 1;

QString relative(const QDir& base, const QString& path) {
  if (path.isEmpty()) return {};
  const QString rel = base.relativeFilePath(path);
  return rel.startsWith("..") ? QDir::cleanPath(path) : rel;
}
QString absolute(const QDir& base, const QString& path) {
  if (path.isEmpty()) return {};
  return QDir::cleanPath(base.absoluteFilePath(path));
}
std::runtime_error error(const QString& file, const QString& what) {
  return std::runtime_error(("project '" + file + "': " + what).toStdString());
}
}  // namespace

void writeProject(const QString& file, const Project& p) {
  const QDir base = QFileInfo(file).absoluteDir();
  QJsonObject o;
  o["format"] = "stria-project";
  o["format_version"] = kProjectFormatVersion;
  o["rig"] = p.rig.startsWith("built-in:") ? p.rig : relative(base, p.rig);
  o["session"] = relative(base, p.session);
  o["calibration"] = relative(base, p.calibration);
  o["cloud"] = relative(base, p.cloud);
  o["targets"] = relative(base, p.targets);
  const QByteArray text = QJsonDocument(o).toJson(QJsonDocument::Indented);
  writeFileAtomic(file.toStdString(), std::string_view(text.constData(), text.size()));
}

Project readProject(const QString& file) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) throw error(file, "cannot be read: " + f.errorString());
  QJsonParseError parse{};
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &parse);
  if (doc.isNull() || !doc.isObject())
    throw error(file, "is not JSON (" + parse.errorString() + " at offset " +
                          QString::number(parse.offset) + ")");
  const QJsonObject o = doc.object();
  if (o.value("format").toString() != "stria-project")
    throw error(file, "key 'format' is not \"stria-project\"; not a Stria project file");
  const int version = o.value("format_version").toInt(-1);
  if (version < 1) throw error(file, "key 'format_version' is missing or not a positive integer");
  if (version > kProjectFormatVersion)
    throw error(file, "format_version " + QString::number(version) +
                          " was written by a newer Stria; update Stria to open it");
  const QDir base = QFileInfo(file).absoluteDir();
  Project p;
  for (const char* key : {"rig", "session", "calibration", "cloud", "targets"})
    if (o.contains(key) && !o.value(key).isString())
      throw error(file, QString("key '%1' must be a string").arg(key));
  const QString rig = o.value("rig").toString("built-in:paper");
  p.rig = rig.startsWith("built-in:") ? rig : absolute(base, rig);
  p.session = absolute(base, o.value("session").toString());
  p.calibration = absolute(base, o.value("calibration").toString());
  p.cloud = absolute(base, o.value("cloud").toString());
  p.targets = absolute(base, o.value("targets").toString());
  return p;
}

}  // namespace stria::gui
