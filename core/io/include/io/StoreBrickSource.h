#pragma once
// A BrickStore as the out-of-core renderers' BrickSource (core/StreamedVolume.h).

#include <memory>

#include "core/BrickSource.h"
#include "io/BrickStore.h"

namespace diaphane::io {

class StoreBrickSource : public BrickSource {
public:
    explicit StoreBrickSource(std::shared_ptr<const BrickStore> store);
    /// Opens the store at path (BrickStore::open's errors).
    static std::shared_ptr<const StoreBrickSource> open(const std::string& path);

    const BrickStore& store() const { return *store_; }
    ScalarType type() const override { return store_->type(); }
    int levelCount() const override { return store_->levelCount(); }
    BrickLevel level(int level) const override;
    glm::dvec3 spacing() const override { return store_->spacing(); }
    glm::dmat4 worldFromVoxel() const override;
    std::optional<glm::dvec2> valueRange() const override { return store_->valueRange(); }
    std::optional<glm::vec2> brickRange(int level, glm::ivec3 brick) const override {
        return store_->brickRange(level, brick);
    }
    void readBrick(int level, glm::ivec3 brick, void* dst) const override {
        store_->readBrick(level, brick, dst);
    }

private:
    std::shared_ptr<const BrickStore> store_;
};

}  // namespace diaphane::io
