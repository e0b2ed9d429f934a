// The Simplified Chinese translation: the compiled .qm embedded in the program loads and serves
// every entry of translations/stria_zh_CN.ts under the contexts the code looks up; switching back
// to English restores the source strings; and the .ts is complete (no unfinished or empty
// translation) and keeps every placeholder of its sources.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QCoreApplication>
#include <QFile>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSet>
#include <QString>
#include <QStringList>
#include <QXmlStreamReader>
#include <vector>

#include "app/gui/gui_main.h"

namespace stria::gui {
namespace {

const QString kTsFile = QStringLiteral(STRIA_SOURCE_DIR "/translations/stria_zh_CN.ts");
constexpr int kListed = 12;  // offending entries named in a failure message

struct TsMessage {
  QString context;
  QString source;
  QString comment;           // disambiguation, part of the lookup key
  QStringList translations;  // the text, or the numerus forms
  QString type;              // "", "unfinished", "obsolete", "vanished"
  bool numerus = false;
  qint64 line = 0;  // of <message> in the .ts
};

// The messages of a Qt Linguist .ts file; `error` is set when it cannot be read or parsed.
std::vector<TsMessage> readTs(const QString& path, QString* error) {
  std::vector<TsMessage> messages;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    *error = QStringLiteral("cannot open %1: %2").arg(path, file.errorString());
    return messages;
  }
  QXmlStreamReader xml(&file);
  QString context;
  while (xml.readNextStartElement()) {
    if (xml.name() == QLatin1String("TS")) continue;  // descend into the root
    if (xml.name() != QLatin1String("context")) {
      xml.skipCurrentElement();
      continue;
    }
    context.clear();
    while (xml.readNextStartElement()) {
      if (xml.name() == QLatin1String("name")) {
        context = xml.readElementText();
      } else if (xml.name() == QLatin1String("message")) {
        TsMessage m;
        m.context = context;
        m.line = xml.lineNumber();
        m.numerus = xml.attributes().value("numerus") == QLatin1String("yes");
        while (xml.readNextStartElement()) {
          if (xml.name() == QLatin1String("source")) {
            m.source = xml.readElementText();
          } else if (xml.name() == QLatin1String("comment")) {
            m.comment = xml.readElementText();
          } else if (xml.name() == QLatin1String("translation")) {
            m.type = xml.attributes().value("type").toString();
            if (m.numerus) {
              while (xml.readNextStartElement()) {
                if (xml.name() == QLatin1String("numerusform"))
                  m.translations << xml.readElementText();
                else
                  xml.skipCurrentElement();
              }
            } else {
              m.translations << xml.readElementText();
            }
          } else {
            xml.skipCurrentElement();  // location, extracomment, translatorcomment, ...
          }
        }
        messages.push_back(m);
      } else {
        xml.skipCurrentElement();
      }
    }
  }
  if (xml.hasError())
    *error = QStringLiteral("%1:%2: %3").arg(path).arg(xml.lineNumber()).arg(xml.errorString());
  return messages;
}

// The messages the program uses (lupdate -no-obsolete drops the others, but be lenient).
std::vector<TsMessage> liveMessages() {
  QString error;
  std::vector<TsMessage> all = readTs(kTsFile, &error);
  EXPECT_TRUE(error.isEmpty()) << error.toStdString();
  std::vector<TsMessage> live;
  for (const TsMessage& m : all)
    if (m.type != QLatin1String("obsolete") && m.type != QLatin1String("vanished"))
      live.push_back(m);
  EXPECT_GT(live.size(), 100u) << "too few messages in " << kTsFile.toStdString()
                               << ": run lupdate (see translations/README.md)";
  return live;
}

QString describe(const TsMessage& m) {
  return QStringLiteral("line %1, %2: \"%3\"").arg(m.line).arg(m.context, m.source);
}

// "N of M entries of <file> <what>:" plus the first few offenders, one a line.
std::string report(const QString& what, const QStringList& offenders, size_t total,
                   const QString& noun = QStringLiteral("entries")) {
  QString text = QStringLiteral("%1 of %2 %3 of %4 %5:\n")
                     .arg(offenders.size())
                     .arg(total)
                     .arg(noun, kTsFile, what);
  for (int i = 0; i < offenders.size() && i < kListed; ++i) text += "  " + offenders[i] + "\n";
  if (offenders.size() > kListed)
    text += QStringLiteral("  ... and %1 more\n").arg(offenders.size() - kListed);
  return text.toStdString();
}

bool hasHan(const QString& s) {
  for (const QChar c : s)
    if (c.unicode() >= 0x4E00 && c.unicode() <= 0x9FFF) return true;
  return false;
}

// Puts the program back in English however the test ends.
struct EnglishAfterwards {
  ~EnglishAfterwards() { installTranslation("en"); }
};

QString translate(const TsMessage& m) {
  const QByteArray context = m.context.toUtf8(), source = m.source.toUtf8(),
                   comment = m.comment.toUtf8();
  return QCoreApplication::translate(context.constData(), source.constData(),
                                     m.comment.isEmpty() ? nullptr : comment.constData());
}

// The .qm compiled from the .ts and embedded under :/translations loads, translates the main
// window's menus, and "en" restores the English source strings.
TEST(Translations, EmbeddedChineseLoadsAndEnglishRestores) {
  EnglishAfterwards restore;
  ASSERT_EQ(installTranslation("zh_CN"), "zh_CN")
      << "the embedded :/translations/stria_zh_CN.qm did not load";
  const QString file_menu = QCoreApplication::translate("stria::gui::MainWindow", "&File");
  EXPECT_NE(file_menu, QStringLiteral("&File"));
  EXPECT_TRUE(hasHan(file_menu)) << file_menu.toStdString();
  EXPECT_TRUE(file_menu.contains(QStringLiteral("(&F)")))
      << "the accelerator is lost: " << file_menu.toStdString();
  const QString camera = QCoreApplication::translate("stria::gui::DevicesPanel", "Camera");
  EXPECT_TRUE(hasHan(camera)) << camera.toStdString();
  EXPECT_EQ(installTranslation("zh"), "zh_CN");  // any Chinese locale gets Simplified Chinese

  ASSERT_EQ(installTranslation("en"), "en");
  EXPECT_EQ(QCoreApplication::translate("stria::gui::MainWindow", "&File"),
            QStringLiteral("&File"));
  EXPECT_EQ(QCoreApplication::translate("stria::gui::DevicesPanel", "Camera"),
            QStringLiteral("Camera"));
}

// Every finished entry of the .ts is served by the embedded translator exactly as written (the
// .qm is compiled from this .ts at build time).
TEST(Translations, EmbeddedTranslationServesEveryEntry) {
  const std::vector<TsMessage> messages = liveMessages();
  EnglishAfterwards restore;
  ASSERT_EQ(installTranslation("zh_CN"), "zh_CN");
  QStringList wrong;
  for (const TsMessage& m : messages) {
    if (!m.type.isEmpty() || m.translations.isEmpty() || m.translations.first().isEmpty()) continue;
    const QString got = translate(m);
    if (got != m.translations.first()) wrong << describe(m) + " gives \"" + got + "\"";
  }
  EXPECT_TRUE(wrong.isEmpty()) << report("are not served by the embedded .qm (rebuild?)", wrong,
                                         messages.size());
}

// The contexts are the classes tr() runs in at run time (moc's fully qualified names, e.g.
// stria::gui::MainWindow). A bare class name means lupdate ran without "-I <source dir>" and
// could not follow the #include "app/..." lines; a bare namespace means a tr() outside a
// Q_OBJECT class or Q_DECLARE_TR_FUNCTIONS: in both cases the text stays English on screen.
TEST(Translations, ContextsAreTheCodesClasses) {
  const std::vector<TsMessage> messages = liveMessages();
  const QRegularExpression qualified(QStringLiteral("^stria::\\w+::\\w+$"));
  QStringList bad;
  QSet<QString> seen;
  for (const TsMessage& m : messages) {
    if (seen.contains(m.context)) continue;
    seen.insert(m.context);
    if (!qualified.match(m.context).hasMatch())
      bad << QStringLiteral("context \"%1\" (%2)").arg(m.context, describe(m));
  }
  EXPECT_TRUE(bad.isEmpty()) << report("are not classes the code looks up (texts stay English)",
                                       bad, seen.size(), QStringLiteral("contexts"));
}

// Every source string has a non-empty translation (all numerus forms), none is unfinished.
TEST(Translations, EveryStringIsTranslated) {
  const std::vector<TsMessage> messages = liveMessages();
  QStringList unfinished, empty;
  for (const TsMessage& m : messages) {
    if (m.type == QLatin1String("unfinished")) {
      unfinished << describe(m);
      continue;
    }
    bool blank = m.translations.isEmpty();
    for (const QString& t : m.translations)
      if (t.trimmed().isEmpty() && !m.source.trimmed().isEmpty()) blank = true;
    if (blank) empty << describe(m);
  }
  EXPECT_TRUE(unfinished.isEmpty()) << report(
      "are <translation type=\"unfinished\"> (translate them, see translations/README.md)",
      unfinished, messages.size());
  EXPECT_TRUE(empty.isEmpty()) << report("have an empty translation", empty, messages.size());
}

// The placeholders %1..%99 (and %n of plural forms) of each source appear in its translation,
// and the translation adds none (QString::arg would fill them with the wrong values).
TEST(Translations, PlaceholdersAreKept) {
  const std::vector<TsMessage> messages = liveMessages();
  const QRegularExpression placeholder(QStringLiteral("%L?([1-9][0-9]?|n)"));
  auto placeholders = [&](const QString& text) {
    QSet<QString> found;
    for (auto it = placeholder.globalMatch(text); it.hasNext();)
      found.insert(it.next().captured(1));
    return found;
  };
  QStringList bad;
  for (const TsMessage& m : messages) {
    const QSet<QString> wanted = placeholders(m.source);
    for (const QString& t : m.translations) {
      if (t.isEmpty()) continue;  // reported by EveryStringIsTranslated
      const QSet<QString> got = placeholders(t);
      if (got == wanted) continue;
      QStringList missing = QSet<QString>(wanted).subtract(got).values(),
                  extra = QSet<QString>(got).subtract(wanted).values();
      missing.sort();
      extra.sort();
      bad << describe(m) + " -> \"" + t + "\"" +
                 (missing.isEmpty() ? QString() : " lacks %" + missing.join(" %")) +
                 (extra.isEmpty() ? QString() : " adds %" + extra.join(" %"));
    }
  }
  EXPECT_TRUE(bad.isEmpty()) << report("lose or add placeholders", bad, messages.size());
}

// Qt's own strings follow the language too: a message box's Yes / No buttons are Chinese.
TEST(Translations, QtsOwnDialogButtonsAreChinese) {
  EnglishAfterwards restore;
  ASSERT_EQ(installTranslation("zh_CN"), "zh_CN");
  QMessageBox box(QMessageBox::Question, "t", "q", QMessageBox::Yes | QMessageBox::No);
  const QString yes = box.button(QMessageBox::Yes)->text();
  const QString no = box.button(QMessageBox::No)->text();
  EXPECT_TRUE(hasHan(yes)) << yes.toStdString();
  EXPECT_TRUE(hasHan(no)) << no.toStdString();
  ASSERT_EQ(installTranslation("en"), "en");
  QMessageBox english(QMessageBox::Question, "t", "q", QMessageBox::Yes | QMessageBox::No);
  EXPECT_FALSE(hasHan(english.button(QMessageBox::Yes)->text()));
}

}  // namespace
}  // namespace stria::gui
