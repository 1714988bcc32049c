// The modality of data whose file gives none comes back with the project exactly as the user
// left it (issue 17): inferred or chosen, and for an MR head the brain preset, not the body one.

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "UiTestSupport.h"
#include "core/Presets.h"
#include "ui/DataInfoPanel.h"
#include "ui/MainWindow.h"
#include "ui/OpenController.h"
#include "ui/ProjectController.h"
#include "ui/SceneDocument.h"
#include "ui/TransferFunctionPanel.h"

namespace diaphane::ui {
namespace {

// A textured MR-like sphere (unsigned values over a dark background) in a file whose name says
// brain: inferred MR, a head.
void writeBrain(const QString& file) {
    QByteArray bytes(
        "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 24 24 24\n"
        "spacings: 8 8 8\nencoding: raw\n\n");
    for (int k = 0; k < 24; ++k)
        for (int j = 0; j < 24; ++j)
            for (int i = 0; i < 24; ++i) {
                const int r2 = (i - 12) * (i - 12) + (j - 12) * (j - 12) + (k - 12) * (k - 12);
                bytes.append(char(r2 < 80 ? 90 + (i * 7 + j * 3 + k) % 100 : 2 + (i + j) % 3));
            }
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

void chooseModality(DataInfoPanel* panel, const QString& code) {
    QComboBox* box = panel->modalityBox();
    const int index = box->findData(code);
    ASSERT_GE(index, 0) << code.toStdString();
    box->setCurrentIndex(index);
    emit box->activated(index);
}

class ModalityProject : public ::testing::Test {
protected:
    void SetUp() override {
        if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
        window_ = test::showMainWindow(32, QSize(120, 90));
        ASSERT_TRUE(window_);
        doc_ = window_->document();
        panel_ = window_->dataInfoPanel();
        file_ = dir_.filePath(QStringLiteral("brain_t1.nrrd"));
        writeBrain(file_);
        QSignalSpy loaded(window_->opener(), &OpenController::loaded);
        window_->opener()->openPath(file_);
        ASSERT_TRUE(test::waitFor([&] { return loaded.count() > 0; }));
        ASSERT_EQ(doc_->info().inferredModality, QStringLiteral("MR"));
        ASSERT_TRUE(doc_->info().headScan);
    }
    bool reopen(const QString& name) { return test::saveAndReopen(*window_, dir_.filePath(name)); }
    QString presetShown() const {
        return window_->transferFunctionPanel()->presetBox()->currentData().toString();
    }
    std::vector<Material> preset(const std::string& name) const {
        return presetMaterials(name, *doc_->scene().volume);
    }

    QTemporaryDir dir_;
    QString file_;
    std::unique_ptr<MainWindow> window_;
    SceneDocument* doc_ = nullptr;
    DataInfoPanel* panel_ = nullptr;
};

TEST_F(ModalityProject, AnInferredMrHeadKeepsTheBrainPresetAfterReopening) {
    EXPECT_EQ(presetShown(), QStringLiteral("mr-brain"));
    EXPECT_EQ(doc_->scene().materials, preset("mr-brain"));
    ASSERT_TRUE(reopen(QStringLiteral("inferred.diaphane")));
    EXPECT_EQ(doc_->info().modality, QStringLiteral("MR"));
    EXPECT_TRUE(doc_->info().headScan) << "the head is a head after reopening too";
    EXPECT_EQ(presetShown(), QStringLiteral("mr-brain")) << "was mr-body";
    EXPECT_EQ(doc_->scene().materials, preset("mr-brain"));
    // Choosing MR again after another modality applies the brain preset, as before saving.
    chooseModality(panel_, QStringLiteral("PT"));
    chooseModality(panel_, QStringLiteral("MR"));
    EXPECT_EQ(doc_->scene().materials, preset("mr-brain"));
}

TEST_F(ModalityProject, TheChosenModalityComesBackExactly) {
    for (const QString code : {QStringLiteral("PT"), QStringLiteral("CT"), QStringLiteral("MR")}) {
        chooseModality(panel_, code);
        const std::vector<Material> materials = doc_->scene().materials;
        // Saved whatever it is, also when it is the inferred one.
        EXPECT_EQ(window_->projects()->currentProject().data.modality, code.toStdString());
        ASSERT_TRUE(reopen(code + QStringLiteral(".diaphane")));
        EXPECT_EQ(doc_->info().modality, code);
        EXPECT_EQ(doc_->info().inferredModality, QStringLiteral("MR"));
        EXPECT_EQ(panel_->modalityBox()->currentData().toString(), code);
        EXPECT_EQ(doc_->scene().materials, materials) << code.toStdString();
    }
}

}  // namespace
}  // namespace diaphane::ui
