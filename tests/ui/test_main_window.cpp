// The main window opens under Xvfb and draws something: a grab is not one flat colour.
#include <QApplication>
#include <QImage>
#include <QSet>
#include <QtTest>

#include "main_window.h"

class MainWindowTest : public QObject {
  Q_OBJECT
private slots:
  void grabIsNotBlank() {
    kp::ui::MainWindow window;
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QImage image = window.grab().toImage();
    QVERIFY(image.width() >= 1000 && image.height() >= 600);
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 7)
      for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
    // A blank or black window has one or two colours; a window with text and chrome has many.
    QVERIFY2(colours.size() > 8, qPrintable(QString("only %1 colours").arg(colours.size())));
  }
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
