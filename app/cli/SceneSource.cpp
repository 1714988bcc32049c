#include "SceneSource.h"

#include "core/Phantoms.h"

namespace diaphane::cli {

Scene loadScene(const Args& args) {
    const auto phantom = args.get("phantom");
    if (!phantom) throw UsageError("no data given: use --phantom head|hand|slab");
    PhantomOptions options;
    options.color = args.flag("color");
    options.size = args.getInt("resolution", options.size, 4, 1024);
    return makePhantom(*phantom, options);
}

}  // namespace diaphane::cli
