// Typed input in every numeric field, as a user types it (issue 18): select the text, type a
// value key by key at a hand's pace (80 ms per key) and a fast typist's (12 ms), then Enter or
// Tab; the document holds the typed value. And undo from the keyboard: Ctrl+Z after Enter, or
// after a click in the view, undoes the edit; Ctrl+Z while the field is being edited undoes the
// typing instead.

#include <gtest/gtest.h>

#include <QAbstractSpinBox>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLineEdit>
#include <QSettings>
#include <QSpinBox>
#include <QTest>
#include <cmath>
#include <functional>
#include <memory>

#include "UiTestSupport.h"
#include "core/Project.h"
#include "ui/CropClipPanel.h"
#include "ui/LightingPanel.h"
#include "ui/MainWindow.h"
#include "ui/MaterialPanel.h"
#include "ui/MovieDialog.h"
#include "ui/ProjectController.h"
#include "ui/ScatteringPanel.h"
#include "ui/SceneDocument.h"
#include "ui/ScreenshotDialog.h"
#include "ui/SpacingDialog.h"
#include "ui/TransferFunctionEditorModel.h"
#include "ui/TransferFunctionPanel.h"
#include "ui/ViewportWidget.h"

namespace diaphane::ui {
namespace {

constexpr int kSlowKeyMs = 80;
constexpr int kFastKeyMs = 12;

QWidget* focused() { return QApplication::focusWidget(); }

double valueOf(const QAbstractSpinBox* box) {
    if (const auto* d = qobject_cast<const QDoubleSpinBox*>(box)) return d->value();
    return qobject_cast<const QSpinBox*>(box)->value();
}

QString describe(const QAbstractSpinBox* box) {
    return QStringLiteral("%1 '%2' (%3)")
        .arg(QString::fromLatin1(box->metaObject()->className()), box->toolTip(), box->text());
}

// A value a few steps from the current one, inside the range, with the box's decimals (a
// fraction of a step, so the decimal point is typed).
double nextValue(const QAbstractSpinBox* box, double steps) {
    const double v = valueOf(box);
    double lo, hi, t;
    if (const auto* d = qobject_cast<const QDoubleSpinBox*>(box)) {
        lo = d->minimum();
        hi = d->maximum();
        const double delta = (steps + 0.45) * d->singleStep();
        t = v + delta <= hi ? v + delta : v - delta;
        if (t < lo) t = lo + 0.37 * (hi - lo);
        const double scale = std::pow(10.0, d->decimals());
        t = std::round(t * scale) / scale;
    } else {
        const auto* i = qobject_cast<const QSpinBox*>(box);
        lo = i->minimum();
        hi = i->maximum();
        const double delta = std::round(steps) * i->singleStep();
        t = v + delta <= hi ? v + delta : v - delta;
        if (t < lo) t = std::round(lo + 0.37 * (hi - lo));
    }
    return t == v ? (v == hi ? lo : hi) : t;
}

QString typed(const QAbstractSpinBox* box, double value) {
    QLocale locale = box->locale();
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    if (const auto* d = qobject_cast<const QDoubleSpinBox*>(box)) {
        return locale.toString(value, 'f', d->decimals());
    }
    return locale.toString(int(std::lround(value)));
}

using test::Commit;
using test::typeInto;

class TypedInputTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
        // A small demo (every edit re-renders), active: typed keys and shortcuts go to it.
        window_ = test::showMainWindow(48, QSize(160, 120), true);
        ASSERT_TRUE(window_);
        setMethod(Method::Unlit);  // cheap frames: the edits, not the renderer, are tested
    }
    void setMethod(Method m) {
        RenderSettings s = doc()->renderSettings();
        s.method = m;
        doc()->setRenderSettings(s, QStringLiteral("method"));
        doc()->undoStack()->clear();
    }
    SceneDocument* doc() const { return window_->document(); }
    // Everything the document saves, as text: what an edit changed.
    // The saved project, less an automatic exposure's measured value: frames measure it at any
    // time and it is no edit (SceneDocument::setMeasuredExposure).
    std::string documentText() const {
        Project p = window_->projects()->currentProject();
        if (p.toneMapping.autoExposure) p.toneMapping.exposure = 1.0f;
        return projectToJson(p, "/tmp/t.diaphane");
    }
    float intensity() const { return doc()->scene().lighting.lights.at(0).intensity; }
    QDoubleSpinBox* intensityBox() const {
        for (auto* box : window_->lightingPanel()->findChildren<QDoubleSpinBox*>()) {
            if (box->toolTip().contains(QStringLiteral("Radiance"))) return box;
        }
        return nullptr;
    }

    // Types into every enabled numeric field of panel, once slowly and once fast, committing
    // by Enter and by Tab, and checks that each value reached the document: it shows in the
    // field, the saved document changed, and undo and redo bring it back and forth.
    void typeIntoEveryField(QWidget* panel, int expectedFields,
                            const std::function<bool(QAbstractSpinBox*)>& only = {}) {
        int fields = 0;
        for (QAbstractSpinBox* box : panel->findChildren<QAbstractSpinBox*>()) {
            if (!box->isEnabledTo(window_.get()) || (only && !only(box))) continue;
            ++fields;
            const std::string name = describe(box).toStdString();
            const double before = valueOf(box);
            const std::string documentBefore = documentText();
            const int index = doc()->undoStack()->index();

            const double slow = nextValue(box, 3);
            typeInto(box, typed(box, slow), kSlowKeyMs, Commit::Enter);
            EXPECT_DOUBLE_EQ(valueOf(box), slow)
                << name << " typed " << typed(box, slow).toStdString();
            EXPECT_TRUE(documentText() != documentBefore)
                << name << ": the document did not change";
            ASSERT_GT(doc()->undoStack()->index(), index) << name;
            doc()->undoStack()->undo();
            EXPECT_DOUBLE_EQ(valueOf(box), before) << name << ": undo";
            EXPECT_TRUE(documentText() == documentBefore) << name << ": undo";
            doc()->undoStack()->redo();
            EXPECT_DOUBLE_EQ(valueOf(box), slow) << name << ": redo shows the document's value";

            const double fast = nextValue(box, 7);
            typeInto(box, typed(box, fast), kFastKeyMs, Commit::Tab);
            EXPECT_NE(focused(), box) << name << ": Tab leaves the field";
            EXPECT_DOUBLE_EQ(valueOf(box), fast)
                << name << " typed " << typed(box, fast).toStdString();
            doc()->undoStack()->undo();
            doc()->undoStack()->redo();
            EXPECT_DOUBLE_EQ(valueOf(box), fast) << name << ": the document holds the value";
        }
        EXPECT_EQ(fields, expectedFields);
    }

    std::unique_ptr<MainWindow> window_;
};

TEST_F(TypedInputTest, LightIntensityTakesTypedDecimalsAtAnyTypingSpeed) {
    QDoubleSpinBox* box = intensityBox();
    ASSERT_TRUE(box);
    typeInto(box, QStringLiteral("0.45"), kSlowKeyMs, Commit::Enter);
    EXPECT_FLOAT_EQ(intensity(), 0.45f) << "was 0.00: the light went off";
    test::screenshot(QStringLiteral("18-13-typed-intensity"));
    EXPECT_EQ(box->text(), QStringLiteral("0.45"));
    typeInto(box, QStringLiteral("0.5"), kFastKeyMs, Commit::Enter);
    EXPECT_FLOAT_EQ(intensity(), 0.5f);
    typeInto(box, QStringLiteral("2.25"), kFastKeyMs, Commit::Tab);
    EXPECT_FLOAT_EQ(intensity(), 2.25f);
}

TEST_F(TypedInputTest, EveryFieldOfTheLightingPanelTakesTypedValues) {
    // A fixed exposure: an automatic one follows each new frame, so undo could not show the
    // value it had before the typing.
    ToneMapping fixed = doc()->toneMapping();
    fixed.autoExposure = false;
    doc()->setToneMapping(fixed, QStringLiteral("Fix exposure"));
    typeIntoEveryField(window_->lightingPanel(), 3);  // intensity, ambient, exposure
    // The ambient strength is the ambient colour's largest channel.
    QDoubleSpinBox* ambient = nullptr;
    for (auto* b : window_->lightingPanel()->findChildren<QDoubleSpinBox*>()) {
        if (b->toolTip().contains(QStringLiteral("ambient"))) ambient = b;
    }
    ASSERT_TRUE(ambient);
    typeInto(ambient, QStringLiteral("0.25"), kSlowKeyMs, Commit::Enter);
    const glm::vec3 a = doc()->scene().lighting.ambient;
    EXPECT_FLOAT_EQ(std::max({a.r, a.g, a.b}), 0.25f);
}

bool inGroupBox(QWidget* w) {
    for (QWidget* p = w->parentWidget(); p; p = p->parentWidget()) {
        if (qobject_cast<QGroupBox*>(p)) return true;
    }
    return false;
}

TEST_F(TypedInputTest, EveryTemplateFieldOfTheMaterialPanelTakesTypedValues) {
    typeIntoEveryField(window_->materialPanel(), 5, inGroupBox);
}

TEST_F(TypedInputTest, EveryOtherFieldOfTheMaterialPanelTakesTypedValues) {
    typeIntoEveryField(window_->materialPanel(), 6, [](QWidget* w) { return !inGroupBox(w); });
    QDoubleSpinBox* opacity = nullptr;
    for (auto* b : window_->materialPanel()->findChildren<QDoubleSpinBox*>()) {
        if (b->toolTip().startsWith(QStringLiteral("Opacity"))) opacity = b;
    }
    ASSERT_TRUE(opacity);
    typeInto(opacity, QStringLiteral("0.45"), kSlowKeyMs, Commit::Enter);
    const int selected = window_->editorModel()->selectedMaterial();
    EXPECT_FLOAT_EQ(doc()->scene().materials.at(std::size_t(selected)).opacity, 0.45f);
}

TEST_F(TypedInputTest, EveryFieldOfTheScatteringPanelTakesTypedValues) {
    setMethod(Method::Templates);  // its template fields are enabled for template methods only
    typeIntoEveryField(window_->scatteringPanel(), 7);
}

TEST_F(TypedInputTest, EveryFieldOfTheCropAndClipPanelTakesTypedValues) {
    Clipping c = doc()->renderSettings().clipping;
    c.cropEnabled = true;  // the groups' fields are enabled while they are on
    c.planeEnabled = true;
    doc()->scene().worldBounds(c.cropMin, c.cropMax);
    doc()->setClipping(c, QStringLiteral("on"));
    typeIntoEveryField(window_->cropClipPanel(), 7);
}

TEST_F(TypedInputTest, TheTransferFunctionPanelsCountTakesTypedValues) {
    // "Materials from luminance into N": a parameter of the button, not a document value.
    auto boxes = window_->transferFunctionPanel()->findChildren<QSpinBox*>();
    ASSERT_EQ(boxes.size(), 1);
    typeInto(boxes.front(), QStringLiteral("5"), kSlowKeyMs, Commit::Enter);
    EXPECT_EQ(boxes.front()->value(), 5);
    typeInto(boxes.front(), QStringLiteral("2"), kFastKeyMs, Commit::Tab);
    EXPECT_EQ(boxes.front()->value(), 2);
}

TEST_F(TypedInputTest, TheDialogsFieldsTakeTypedValues) {
    auto typeEach = [](QWidget* dialog, const std::vector<QString>& texts) {
        dialog->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(dialog));
        dialog->activateWindow();
        ASSERT_TRUE(QTest::qWaitForWindowActive(dialog));
        auto boxes = dialog->findChildren<QAbstractSpinBox*>();
        ASSERT_EQ(boxes.size(), qsizetype(texts.size()));
        // Tab from field to field: Enter in a dialog's field commits it and presses OK.
        for (int i = 0; i < int(boxes.size()); ++i) {
            if (!boxes[i]->isEnabled()) continue;
            typeInto(boxes[i], texts[std::size_t(i)], i % 2 ? kFastKeyMs : kSlowKeyMs, Commit::Tab);
        }
        EXPECT_TRUE(dialog->isVisible());
    };
    {
        ScreenshotDialog shot(QSize(320, 240), window_.get());
        typeEach(&shot, {QStringLiteral("1024"), QStringLiteral("768")});
        EXPECT_EQ(shot.options().width, 1024);
        EXPECT_EQ(shot.options().height, 768);
    }
    {
        SpacingDialog spacing(QStringLiteral("/tmp/slices"), window_.get());
        typeEach(&spacing, {QStringLiteral("0.45"), QStringLiteral("0.5"), QStringLiteral("1.25")});
        EXPECT_EQ(spacing.spacing(), glm::dvec3(0.45, 0.5, 1.25));
    }
    {
        MovieDialog movie(
            QSize(320, 240), [] { return Camera{}; }, window_.get());
        auto boxes = movie.findChildren<QAbstractSpinBox*>();
        std::vector<QString> texts;
        for (QAbstractSpinBox* b : boxes) texts.push_back(typed(b, nextValue(b, 2)));
        std::vector<double> expected;
        for (QAbstractSpinBox* b : boxes) expected.push_back(nextValue(b, 2));
        typeEach(&movie, texts);
        for (int i = 0; i < int(boxes.size()); ++i) {
            if (!boxes[i]->isEnabled()) continue;
            EXPECT_DOUBLE_EQ(valueOf(boxes[i]), expected[std::size_t(i)])
                << describe(boxes[i]).toStdString();
        }
        // The options are what was typed.
        const MovieOptions o = movie.options();
        std::vector<int> sides;
        for (auto* b : movie.findChildren<QSpinBox*>()) sides.push_back(b->value());
        ASSERT_EQ(sides.size(), 2u);
        EXPECT_EQ(o.width, sides[0]);
        EXPECT_EQ(o.height, sides[1]);
        for (auto* b : movie.findChildren<QDoubleSpinBox*>()) {
            if (b->suffix() == QStringLiteral(" fps")) {
                EXPECT_DOUBLE_EQ(o.fps, b->value());
            }
            if (b->suffix() == QStringLiteral(" s")) {
                EXPECT_DOUBLE_EQ(o.durationSec, b->value());
            }
        }
    }
}

TEST_F(TypedInputTest, CtrlZAfterEnterUndoesTheEditFromTheFieldAndFromTheView) {
    QDoubleSpinBox* box = intensityBox();
    ASSERT_TRUE(box);
    const float original = intensity();

    // Enter, then Ctrl+Z with the focus still in the field.
    typeInto(box, QStringLiteral("0.45"), kSlowKeyMs, Commit::Enter);
    ASSERT_FLOAT_EQ(intensity(), 0.45f);
    ASSERT_EQ(focused(), box);
    QTest::keyClick(focused(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_FLOAT_EQ(intensity(), original) << "Ctrl+Z after Enter undoes the edit";
    EXPECT_DOUBLE_EQ(box->value(), original);
    QTest::keyClick(focused(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_FLOAT_EQ(intensity(), 0.45f) << "and Ctrl+Shift+Z redoes it";
    doc()->undoStack()->undo();

    // Enter, a click in the view (which takes the focus), Ctrl+Z.
    typeInto(box, QStringLiteral("0.3"), kSlowKeyMs, Commit::Enter);
    ASSERT_FLOAT_EQ(intensity(), 0.3f);
    ViewportWidget* view = window_->viewport();
    QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(view->width() / 2, view->height() / 2));
    EXPECT_EQ(focused(), view) << "a click in the view takes the keyboard focus";
    QTest::keyClick(focused(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_FLOAT_EQ(intensity(), original);
    EXPECT_DOUBLE_EQ(box->value(), original);
    QTest::keyClick(focused(), Qt::Key_Y, Qt::ControlModifier);
    EXPECT_FLOAT_EQ(intensity(), 0.3f) << "Ctrl+Y redoes from the view";
}

TEST_F(TypedInputTest, ClickingTheViewCommitsTheFieldBeingTyped) {
    QDoubleSpinBox* box = intensityBox();
    ASSERT_TRUE(box);
    typeInto(box, QStringLiteral("1.75"), kFastKeyMs, Commit::None);
    ViewportWidget* view = window_->viewport();
    QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(view->width() / 2, view->height() / 2));
    EXPECT_EQ(focused(), view);
    EXPECT_FLOAT_EQ(intensity(), 1.75f) << "leaving the field commits it";
}

TEST_F(TypedInputTest, CtrlZWhileTypingUndoesTheTypingNotTheDocument) {
    QDoubleSpinBox* box = intensityBox();
    ASSERT_TRUE(box);
    // An earlier edit on the stack, which Ctrl+Z in the field being edited must not undo.
    typeInto(box, QStringLiteral("0.8"), kFastKeyMs, Commit::Enter);
    ASSERT_FLOAT_EQ(intensity(), 0.8f);
    const int index = doc()->undoStack()->index();
    const QString shown = box->text();

    typeInto(box, QStringLiteral("3.5"), kSlowKeyMs, Commit::None);
    EXPECT_EQ(box->text(), QStringLiteral("3.5"));
    QTest::keyClick(focused(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(doc()->undoStack()->index(), index) << "the document's history is untouched";
    EXPECT_FLOAT_EQ(intensity(), 0.8f);
    EXPECT_EQ(box->text(), shown) << "the field's typing is undone";
    QTest::keyClick(focused(), Qt::Key_Return);
    EXPECT_FLOAT_EQ(intensity(), 0.8f);
}

}  // namespace
}  // namespace diaphane::ui
