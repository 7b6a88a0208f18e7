// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/charts/svg_to_png.hpp"

#include <QBuffer>
#include <QByteArray>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QSvgRenderer>

#include <memory>

namespace cablecell::widgets {
namespace {

QtMessageHandler previous_handler = nullptr;

// The command line's own application, started only to draw text: Qt's remarks about the session
// it runs in (no XDG_RUNTIME_DIR when run from cron or a container) are not the user's concern
// and would mix into the command's standard error. Everything else goes on as before.
void quiet_session_remarks(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.startsWith(QLatin1String("QStandardPaths: "))) return;
  if (previous_handler != nullptr) previous_handler(type, context, message);
}

void ensure_application() {
  if (QCoreApplication::instance() != nullptr) return;
  previous_handler = qInstallMessageHandler(quiet_session_remarks);
  // Text needs a QGuiApplication; the offscreen platform needs no display.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "cablecell";
  static char* argv[] = {name, nullptr};
  static std::unique_ptr<QGuiApplication> app = std::make_unique<QGuiApplication>(argc, argv);
}

bool fail(std::string* error, const std::string& why) {
  if (error != nullptr) *error = why;
  return false;
}

}  // namespace

bool render_svg_to_png(std::string_view svg, std::string& png, std::string* error, double scale) {
  ensure_application();
  QSvgRenderer renderer(QByteArray(svg.data(), static_cast<qsizetype>(svg.size())));
  if (!renderer.isValid()) return fail(error, "the SVG is not valid");
  const QSize size = (QSizeF(renderer.defaultSize()) * scale).toSize();
  if (size.isEmpty()) return fail(error, "the SVG has no size");
  QImage image(size, QImage::Format_RGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    renderer.render(&painter);
  }
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return fail(error, "PNG encoding failed");
  png.assign(bytes.constData(), static_cast<std::size_t>(bytes.size()));
  return true;
}

bool svg_to_png(std::string_view svg, const std::filesystem::path& png, std::string* error, double scale) {
  std::string bytes;
  std::string why;
  if (!render_svg_to_png(svg, bytes, &why, scale))
    return fail(error, "cannot render '" + png.string() + "': " + why);
  QSaveFile file(QString::fromStdString(png.string()));
  if (!file.open(QIODevice::WriteOnly))
    return fail(error, "cannot write '" + png.string() + "': " + file.errorString().toStdString());
  if (file.write(bytes.data(), static_cast<qint64>(bytes.size())) != static_cast<qint64>(bytes.size())) {
    file.cancelWriting();
    return fail(error, "cannot write '" + png.string() + "': " + file.errorString().toStdString());
  }
  if (!file.commit())
    return fail(error, "cannot write '" + png.string() + "': " + file.errorString().toStdString());
  return true;
}

}  // namespace cablecell::widgets
