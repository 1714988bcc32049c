#include "ui/VolumeLoadJob.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>
#include <exception>
#include <mutex>

#include "core/Error.h"
#include "io/LabelVolume.h"
#include "io/LoadCancelled.h"
#include "io/VolumeLoader.h"

namespace diaphane::ui {
namespace {

// Runs work, turning every failure into a sentence about a file.
VolumeLoadJob::Result guarded(const QString& path,
                              const std::function<void(VolumeLoadJob::Result&)>& work) {
    VolumeLoadJob::Result r;
    try {
        work(r);
        r.ok = true;
    } catch (const io::LoadCancelled&) {
        r.cancelled = true;
    } catch (const Error& e) {
        r.subject = e.subject().empty() ? path : QString::fromStdString(e.subject());
        r.reason = QString::fromStdString(e.reason());
    } catch (const std::bad_alloc&) {
        r.subject = path;
        r.reason = QCoreApplication::translate("VolumeLoadJob", "not enough memory to load it");
    } catch (const std::exception& e) {
        r.subject = path;
        r.reason = QString::fromUtf8(e.what());
    }
    return r;
}

}  // namespace

VolumeLoadJob::VolumeLoadJob(QObject* parent) : QObject(parent) {
    connect(&watcher_, &QFutureWatcher<Result>::finished, this, [this] {
        result_ = watcher_.result();
        emit finished();
    });
}

VolumeLoadJob::~VolumeLoadJob() {
    cancel();
    watcher_.waitForFinished();
}

void VolumeLoadJob::attachProgress(io::LoadRequest& request) {
    auto cancelled = cancelled_;
    // Shared with the loader's threads (one call at a time, but from several threads).
    auto last = std::make_shared<std::pair<double, std::string>>(-1.0, std::string());
    request.progress = [this, cancelled, last](double fraction, const std::string& stage) {
        if (fraction - last->first >= 0.01 || stage != last->second || fraction >= 1.0) {
            *last = {fraction, stage};
            const QString text = QString::fromStdString(stage);
            // The job outlives the work (its destructor waits), so `this` is valid here.
            QMetaObject::invokeMethod(
                this, [this, fraction, text] { emit progress(fraction, text); },
                Qt::QueuedConnection);
        }
        return !cancelled->load();
    };
}

void VolumeLoadJob::start(std::function<Result()> work) {
    watcher_.setFuture(QtConcurrent::run(std::move(work)));
}

VolumeLoadJob* VolumeLoadJob::scan(io::LoadRequest request, QObject* parent) {
    auto* job = new VolumeLoadJob(parent);
    job->attachProgress(request);
    const QString path = QString::fromStdString(request.path);
    job->start([request, path] {
        return guarded(path, [&](Result& r) { r.series = io::scanSeries(request); });
    });
    return job;
}

VolumeLoadJob* VolumeLoadJob::load(io::LoadRequest request, const RenderSettings& current,
                                   QObject* parent) {
    auto* job = new VolumeLoadJob(parent);
    job->attachProgress(request);
    const QString path = QString::fromStdString(request.path);
    job->start([request, path, current] {
        return guarded(path, [&](Result& r) {
            r.loaded = io::loadVolume(request);
            r.scene = sceneFromVolume(r.loaded, path, current);
        });
    });
    return job;
}

VolumeLoadJob* VolumeLoadJob::labels(io::LoadRequest request, io::LoadedVolume volume,
                                     VolumeInfo base, const RenderSettings& current,
                                     QObject* parent) {
    auto* job = new VolumeLoadJob(parent);
    job->attachProgress(request);
    const QString path = QString::fromStdString(request.path);
    job->start([request, volume, base, path, current] {
        return guarded(path, [&](Result& r) {
            std::shared_ptr<Volume> labels = io::loadLabelVolume(request, volume);
            io::LabelTable table;
            // A table next to the label file (labels.tsv / labels.txt), as slice stacks have.
            const QFileInfo file(path);
            for (const char* name : {"labels.tsv", "labels.txt"}) {
                const QString candidate = file.absoluteDir().filePath(QString::fromLatin1(name));
                if (QFileInfo::exists(candidate)) {
                    table = io::LabelTable::read(candidate.toStdString());
                    break;
                }
            }
            r.scene = sceneFromLabels(std::move(labels), table, base, path, current);
        });
    });
    return job;
}

}  // namespace diaphane::ui
