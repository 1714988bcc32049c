#pragma once
// One undoable edit of a value (Tiled's ChangeValue<T>): the value before and after, and how to
// put a value back into the document. Consecutive commands of one drag (same mergeId and
// mergeSerial) merge into one, so a drag is a single undo step; a drag that ends where it
// started leaves no step at all.

#include <QUndoCommand>
#include <concepts>
#include <functional>
#include <utility>

namespace diaphane::ui {

template <typename T>
class ChangeValue : public QUndoCommand {
public:
    using Apply = std::function<void(const T&)>;

    /// Commands with the same mergeId and the same non-zero mergeSerial (one gesture) merge;
    /// mergeSerial 0 never merges.
    ChangeValue(const QString& text, Apply apply, T before, T after, int mergeId = -1,
                quint64 mergeSerial = 0)
        : QUndoCommand(text),
          apply_(std::move(apply)),
          before_(std::move(before)),
          after_(std::move(after)),
          mergeId_(mergeId),
          mergeSerial_(mergeSerial) {}

    void undo() override { apply_(before_); }
    void redo() override { apply_(after_); }
    int id() const override { return mergeSerial_ == 0 ? -1 : mergeId_; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* o = dynamic_cast<const ChangeValue<T>*>(other);
        if (!o || o->mergeSerial_ != mergeSerial_) return false;
        after_ = o->after_;
        if constexpr (std::equality_comparable<T>) setObsolete(after_ == before_);
        return true;
    }

    const T& before() const { return before_; }
    const T& after() const { return after_; }

private:
    Apply apply_;
    T before_;
    T after_;
    int mergeId_;
    quint64 mergeSerial_;
};

}  // namespace diaphane::ui
