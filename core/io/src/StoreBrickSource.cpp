#include "io/StoreBrickSource.h"

namespace diaphane::io {

StoreBrickSource::StoreBrickSource(std::shared_ptr<const BrickStore> store)
    : store_(std::move(store)) {}

std::shared_ptr<const StoreBrickSource> StoreBrickSource::open(const std::string& path) {
    return std::make_shared<StoreBrickSource>(BrickStore::open(path));
}

BrickLevel StoreBrickSource::level(int level) const {
    const BrickStoreLevel& l = store_->level(level);
    BrickLevel out;
    out.dims = l.dims;
    out.brickSize = l.brickSize;
    out.brickCount = l.brickCount;
    out.factor = l.factor;
    return out;
}

glm::dmat4 StoreBrickSource::worldFromVoxel() const {
    glm::dmat4 w(1.0);
    for (int a = 0; a < 3; ++a) {
        w[a] = glm::dvec4(store_->direction()[a] * store_->spacing()[a], 0.0);
    }
    w[3] = glm::dvec4(store_->origin(), 1.0);
    return w;
}

}  // namespace diaphane::io
