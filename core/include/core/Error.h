#pragma once
// Bad user data (a file that will not load, a malformed argument): an exception that carries the
// file (or other subject) and the reason, so the UI and the CLI can show one sentence.

#include <stdexcept>
#include <string>

namespace diaphane {

class Error : public std::runtime_error {
public:
    Error(std::string subject, std::string reason)
        : std::runtime_error(subject.empty() ? reason : subject + ": " + reason),
          subject_(std::move(subject)),
          reason_(std::move(reason)) {}
    explicit Error(std::string reason) : Error(std::string(), std::move(reason)) {}

    /// The file or object the error is about; may be empty.
    const std::string& subject() const { return subject_; }
    /// Why it failed, as a sentence fragment ("not a DICOM file").
    const std::string& reason() const { return reason_; }

private:
    std::string subject_;
    std::string reason_;
};

}  // namespace diaphane
