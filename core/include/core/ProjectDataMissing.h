#pragma once
// A project that parsed but whose data is not where it says: a distinct error, so the
// application can offer to locate the data and carry on with the rest of the project.

#include <string>
#include <utility>

#include "core/Error.h"
#include "core/Project.h"

namespace diaphane {

class ProjectDataMissing : public Error {
public:
    enum class Role { Data, Labels };

    ProjectDataMissing(std::string projectFile, Project project, std::string missingPath, Role role)
        : Error(std::move(projectFile), (role == Role::Data ? "the data " : "the label map ") +
                                            missingPath + " was not found"),
          project_(std::move(project)),
          missingPath_(std::move(missingPath)),
          role_(role) {}

    /// Everything the file holds, with the missing path as resolved (set the path found by the
    /// user and build the scene from it).
    const Project& project() const { return project_; }
    const std::string& missingPath() const { return missingPath_; }
    Role role() const { return role_; }

private:
    Project project_;
    std::string missingPath_;
    Role role_;
};

}  // namespace diaphane
