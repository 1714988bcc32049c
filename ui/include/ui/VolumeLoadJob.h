#pragma once
// One read through the io library on a worker thread (QtConcurrent): scanning a path for series,
// loading a volume and turning it into a scene, or loading a label map onto a volume's grid.
// Progress arrives as a queued signal; cancel() makes the loader's progress callback say stop,
// so io::loadVolume throws io::LoadCancelled. Destroying a job cancels it and waits for it.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <vector>

#include "io/LoadRequest.h"
#include "io/LoadedVolume.h"
#include "io/SeriesInfo.h"
#include "ui/SceneFromVolume.h"

namespace diaphane::ui {

class VolumeLoadJob : public QObject {
    Q_OBJECT
public:
    struct Result {
        bool ok = false;
        bool cancelled = false;
        QString subject;                     ///< the file the error is about
        QString reason;                      ///< why, as a sentence fragment
        std::vector<io::SeriesInfo> series;  ///< scan
        io::LoadedVolume loaded;             ///< load
        LoadedScene scene;                   ///< load and labels
    };

    /// Lists the series at request.path (headers only).
    static VolumeLoadJob* scan(io::LoadRequest request, QObject* parent);
    /// Loads the volume and builds its scene (current: the settings in use).
    static VolumeLoadJob* load(io::LoadRequest request, const RenderSettings& current,
                               QObject* parent);
    /// Loads a label map onto `volume`'s grid and builds the label-classified scene.
    static VolumeLoadJob* labels(io::LoadRequest request, io::LoadedVolume volume, VolumeInfo base,
                                 const RenderSettings& current, QObject* parent);
    ~VolumeLoadJob() override;

    void cancel() { cancelled_->store(true); }
    bool running() const { return watcher_.isRunning(); }
    /// Valid after finished().
    const Result& result() const { return result_; }

signals:
    void progress(double fraction, const QString& stage);
    void finished();

private:
    explicit VolumeLoadJob(QObject* parent);
    /// The request's progress callback: forwards at most every 1% or stage change and answers
    /// whether to go on.
    void attachProgress(io::LoadRequest& request);
    void start(std::function<Result()> work);

    QFutureWatcher<Result> watcher_;
    std::shared_ptr<std::atomic<bool>> cancelled_ = std::make_shared<std::atomic<bool>>(false);
    Result result_;
};

}  // namespace diaphane::ui
