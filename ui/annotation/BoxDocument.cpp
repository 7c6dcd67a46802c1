#include "ui/annotation/BoxDocument.h"

#include <algorithm>

#include "ui/annotation/BoxCommands.h"

namespace hf::ui {

namespace {
constexpr int kMaxClass = 65535;

bool sameBox(const annotate::WorldBox& a, const annotate::WorldBox& b) {
  return a.id == b.id && a.classId == b.classId && a.model == b.model && a.size == b.size &&
         a.worldFromObject.matrix() == b.worldFromObject.matrix();
}
}  // namespace

bool operator==(const DocumentBox& a, const DocumentBox& b) { return a.ready == b.ready && sameBox(a.box, b.box); }

annotate::BoxEdit toProjectEdit(const SessionEdit& edit, std::int64_t frame) {
  annotate::BoxEdit result;
  result.firstFrame = frame;
  if (edit.kind == SessionEdit::Kind::Set) {
    result.kind = annotate::BoxEdit::Kind::Set;
    result.box = edit.box;
  } else {
    result.kind = annotate::BoxEdit::Kind::Remove;
    result.removeId = edit.box.id;
  }
  return result;
}

std::vector<DocumentBox> documentBoxesAt(const annotate::AnnotationProject& project, std::int64_t frame) {
  std::vector<DocumentBox> boxes;
  for (const annotate::WorldBox& box : project.boxesAt(frame)) boxes.push_back({box, true});
  return boxes;
}

BoxDocument::BoxDocument(QObject* parent) : QObject(parent) {
  static const int registered = qRegisterMetaType<hf::ui::SessionEdit>();
  (void)registered;
}

const DocumentBox* BoxDocument::find(int id) const {
  for (const DocumentBox& box : boxes_)
    if (box.box.id == id) return &box;
  return nullptr;
}

int BoxDocument::nextFreeId() const {
  int id = idFloor_;
  for (const DocumentBox& box : boxes_) id = std::max(id, box.box.id + 1);
  return id;
}

void BoxDocument::select(int id) {
  if (!find(id)) id = 0;
  if (id == selectedId_) return;
  selectedId_ = id;
  emit selectionChanged(id);
}

void BoxDocument::selectNext() {
  if (boxes_.empty()) return select(0);
  auto after = std::find_if(boxes_.begin(), boxes_.end(), [&](const DocumentBox& b) { return b.box.id > selectedId_; });
  select(after == boxes_.end() ? boxes_.front().box.id : after->box.id);
}

void BoxDocument::selectPrevious() {
  if (boxes_.empty()) return select(0);
  auto before = std::find_if(boxes_.rbegin(), boxes_.rend(), [&](const DocumentBox& b) {
    return selectedId_ == 0 || b.box.id < selectedId_;
  });
  select(before == boxes_.rend() ? boxes_.back().box.id : before->box.id);
}

void BoxDocument::incrementClass() { setCurrentClass(currentClass_ + 1); }
void BoxDocument::decrementClass() { setCurrentClass(currentClass_ - 1); }

void BoxDocument::setCurrentClass(int classId) {
  classId = std::clamp(classId, 1, kMaxClass);
  if (classId == currentClass_) return;
  currentClass_ = classId;
  emit currentClassChanged(classId);
}

void BoxDocument::reserveIdsBelow(int id) { idFloor_ = std::max(idFloor_, id); }

int BoxDocument::addBox(annotate::WorldBox box, bool ready) {
  if (box.id <= 0) box.id = nextFreeId();
  if (box.classId <= 0) box.classId = currentClass_;
  idFloor_ = std::max(idFloor_, box.id + 1);
  push(box.id, DocumentBox{box, ready}, BoxField::Exists, 0);
  select(box.id);
  return box.id;
}

bool BoxDocument::removeBox(int id) {
  if (!find(id)) return false;
  return push(id, std::nullopt, BoxField::Exists, 0);
}

bool BoxDocument::markReady(int id) {
  const DocumentBox* current = find(id);
  if (!current || current->ready) return false;
  DocumentBox after = *current;
  after.ready = true;
  return push(id, after, BoxField::Ready, 0);
}

bool BoxDocument::setShape(int id, const BoxShape& shape, int dragId) {
  const DocumentBox* current = find(id);
  if (!current) return false;
  DocumentBox after = *current;
  after.box.worldFromObject = shape.worldFromObject;
  after.box.size = shape.size.cwiseMax(kMinBoxEdge);
  return push(id, after, BoxField::Shape, dragId);
}

bool BoxDocument::setPose(int id, const Pose& worldFromObject, int dragId) {
  const DocumentBox* current = find(id);
  return current && setShape(id, BoxShape{worldFromObject, current->box.size}, dragId);
}

bool BoxDocument::setSize(int id, const Eigen::Vector3f& size, int dragId) {
  const DocumentBox* current = find(id);
  return current && setShape(id, BoxShape{current->box.worldFromObject, size}, dragId);
}

bool BoxDocument::setClass(int id, int classId) {
  const DocumentBox* current = find(id);
  if (!current || classId < 1 || classId > kMaxClass) return false;
  DocumentBox after = *current;
  after.box.classId = classId;
  return push(id, after, BoxField::Class, 0);
}

bool BoxDocument::rename(int id, const std::string& name) {
  const DocumentBox* current = find(id);
  if (!current) return false;
  DocumentBox after = *current;
  after.box.model = name;
  return push(id, after, BoxField::Name, 0);
}

bool BoxDocument::rotate(int id, int axis, float radians, int dragId) {
  const DocumentBox* current = find(id);
  return current && setShape(id, rotatedAboutCentre(BoxShape::of(current->box), axis, radians), dragId);
}

int BoxDocument::beginDrag() {
  activeDragId_ = nextDragId_++;
  return activeDragId_;
}

void BoxDocument::endDrag(int dragId) {
  if (dragId == 0) return;
  if (activeDragId_ == dragId) activeDragId_ = 0;
  // Only the newest command can still be merging with this drag.
  const int top = undo_.index() - 1;
  if (top < 0) return;
  auto* command = const_cast<ChangeBoxCommand*>(dynamic_cast<const ChangeBoxCommand*>(undo_.command(top)));
  if (!command || command->dragId() != dragId) return;
  command->close();
  if (const DocumentBox* box = find(command->boxId()); box && box->ready)
    emit sessionEdit(SessionEdit{SessionEdit::Kind::Set, box->box}, false);
}

bool BoxDocument::push(int id, std::optional<DocumentBox> after, BoxField field, int dragId) {
  std::optional<DocumentBox> before;
  if (const DocumentBox* current = find(id)) before = *current;
  if (before == after) return false;
  undo_.push(new ChangeBoxCommand(this, id, std::move(before), std::move(after), field, dragId));
  return true;
}

void BoxDocument::applyBox(int id, const std::optional<DocumentBox>& box, bool interim) {
  auto it = std::find_if(boxes_.begin(), boxes_.end(), [&](const DocumentBox& b) { return b.box.id == id; });
  const bool wasReady = it != boxes_.end() && it->ready;
  if (box) {
    if (it != boxes_.end()) {
      *it = *box;
    } else {
      auto at = std::lower_bound(boxes_.begin(), boxes_.end(), id,
                                 [](const DocumentBox& b, int value) { return b.box.id < value; });
      boxes_.insert(at, *box);
    }
  } else if (it != boxes_.end()) {
    boxes_.erase(it);
  }
  emit changed(id);
  if (box && box->ready)
    emit sessionEdit(SessionEdit{SessionEdit::Kind::Set, box->box}, interim);
  else if (wasReady) {
    annotate::WorldBox removed;
    removed.id = id;
    emit sessionEdit(SessionEdit{SessionEdit::Kind::Remove, removed}, false);
  }
  if (!box && selectedId_ == id) select(0);
}

void BoxDocument::syncReadyBoxes(const std::vector<annotate::WorldBox>& boxes) {
  std::vector<DocumentBox> next;
  for (const DocumentBox& box : boxes_)
    if (!box.ready) next.push_back(box);
  for (const annotate::WorldBox& box : boxes) {
    next.erase(std::remove_if(next.begin(), next.end(), [&](const DocumentBox& b) { return b.box.id == box.id; }),
               next.end());
    next.push_back({box, true});
    idFloor_ = std::max(idFloor_, box.id + 1);
  }
  std::sort(next.begin(), next.end(), [](const DocumentBox& a, const DocumentBox& b) { return a.box.id < b.box.id; });
  std::vector<int> touched;
  for (const DocumentBox& box : boxes_) touched.push_back(box.box.id);
  for (const DocumentBox& box : next) touched.push_back(box.box.id);
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  std::vector<DocumentBox> previous = std::move(boxes_);
  boxes_ = std::move(next);
  for (int id : touched) {
    auto in = [&](const std::vector<DocumentBox>& list) -> const DocumentBox* {
      for (const DocumentBox& b : list)
        if (b.box.id == id) return &b;
      return nullptr;
    };
    const DocumentBox *a = in(previous), *b = in(boxes_);
    if (!a || !b || !(*a == *b)) emit changed(id);
  }
  if (!find(selectedId_)) select(0);
}

}  // namespace hf::ui
