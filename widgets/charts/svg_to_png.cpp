#include "widgets/charts/svg_to_png.hpp"

#include <QByteArray>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QSvgRenderer>

#include <memory>

namespace cablecell::widgets {
namespace {

void ensure_application() {
  if (QCoreApplication::instance() != nullptr) return;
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

bool svg_to_png(std::string_view svg, const std::filesystem::path& png, std::string* error, double scale) {
  ensure_application();
  QSvgRenderer renderer(QByteArray(svg.data(), static_cast<qsizetype>(svg.size())));
  if (!renderer.isValid()) return fail(error, "cannot render '" + png.string() + "': the SVG is not valid");
  const QSize size = (QSizeF(renderer.defaultSize()) * scale).toSize();
  if (size.isEmpty()) return fail(error, "cannot render '" + png.string() + "': the SVG has no size");
  QImage image(size, QImage::Format_RGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    renderer.render(&painter);
  }
  QSaveFile file(QString::fromStdString(png.string()));
  if (!file.open(QIODevice::WriteOnly))
    return fail(error, "cannot write '" + png.string() + "': " + file.errorString().toStdString());
  if (!image.save(&file, "PNG")) {
    file.cancelWriting();
    return fail(error, "cannot write '" + png.string() + "': PNG encoding failed");
  }
  if (!file.commit())
    return fail(error, "cannot write '" + png.string() + "': " + file.errorString().toStdString());
  return true;
}

}  // namespace cablecell::widgets
