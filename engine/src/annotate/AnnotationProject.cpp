#include "hf/annotate/AnnotationProject.h"

#include <algorithm>
#include <cmath>

#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/CameraFile.h"
#include "hf/io/Json.h"

namespace hf::annotate {

std::vector<WorldBox> AnnotationProject::boxesAt(std::int64_t frame) const {
  std::vector<WorldBox> boxes;
  for (const BoxEdit& edit : edits) {
    if (edit.firstFrame > frame) continue;
    const int id = edit.kind == BoxEdit::Kind::Set ? edit.box.id : edit.removeId;
    const auto it = std::find_if(boxes.begin(), boxes.end(), [&](const WorldBox& b) { return b.id == id; });
    if (edit.kind == BoxEdit::Kind::Remove) {
      if (it != boxes.end()) boxes.erase(it);
    } else if (it != boxes.end()) {
      *it = edit.box;
    } else {
      boxes.push_back(edit.box);
    }
  }
  return boxes;
}

namespace {

int editedId(const BoxEdit& edit) { return edit.kind == BoxEdit::Kind::Set ? edit.box.id : edit.removeId; }

// An edit appended last decides box `id` at every frame from `firstFrame` on, whatever
// came before it in the list; an earlier edit of that box at that same frame applies to
// no other frame, so it no longer shows anywhere.
void dropOverridden(std::vector<BoxEdit>& edits, std::int64_t firstFrame, int id) {
  std::erase_if(edits, [&](const BoxEdit& e) { return e.firstFrame == firstFrame && editedId(e) == id; });
}

}  // namespace

void AnnotationProject::setBox(std::int64_t firstFrame, const WorldBox& box) {
  validateWorldBox(box, "project edit");
  dropOverridden(edits, firstFrame, box.id);
  BoxEdit edit;
  edit.firstFrame = firstFrame;
  edit.box = box;
  edits.push_back(edit);
}

void AnnotationProject::removeBox(std::int64_t firstFrame, int id) {
  dropOverridden(edits, firstFrame, id);
  BoxEdit edit;
  edit.firstFrame = firstFrame;
  edit.kind = BoxEdit::Kind::Remove;
  edit.removeId = id;
  edits.push_back(edit);
}

int AnnotationProject::nextFreeId() const {
  int id = 0;
  for (const BoxEdit& edit : edits) id = std::max(id, editedId(edit));
  return id + 1;
}

void AnnotationProject::validate(const std::string& context) const {
  if (intrinsics) intrinsics->validate(context + ": intrinsics");
  if (!(volume.size > 0.0f) || !std::isfinite(volume.size))
    throw Error(context + ": volume size must be a positive number of metres");
  if (volume.voxels < 16 || volume.voxels > 1024) throw Error(context + ": volume voxels must be in 16..1024");
  if (volume.pose && !isFinite(*volume.pose)) throw Error(context + ": volume pose is not finite");
  if (!(mask.depthTolerance >= 0.0f) || !(mask.floorMargin >= 0.0f) || !std::isfinite(mask.depthTolerance) ||
      !std::isfinite(mask.floorMargin))
    throw Error(context + ": mask depth tolerance and floor margin must be >= 0");
  if (!(mask.minVisibleFraction >= 0.0f && mask.minVisibleFraction <= 1.0f))
    throw Error(context + ": mask min visible fraction must be in [0, 1]");
  if (!(tracking.photometricWeight >= 0.0f) || !std::isfinite(tracking.photometricWeight))
    throw Error(context + ": tracking photometric weight must be >= 0");
  if (every < 1) throw Error(context + ": every must be >= 1");
  for (std::size_t i = 0; i < edits.size(); ++i) {
    const BoxEdit& e = edits[i];
    const std::string where = context + ": edit " + std::to_string(i);
    if (e.firstFrame < 0) throw Error(where + ": first frame must be >= 0");
    if (e.kind == BoxEdit::Kind::Set) validateWorldBox(e.box, where);
    if (e.kind == BoxEdit::Kind::Remove && (e.removeId < 1 || e.removeId > 65535))
      throw Error(where + ": removed id must be in 1..65535");
  }
}

std::string projectToJson(const AnnotationProject& p) {
  p.validate("project");
  io::JsonWriter w;
  w.beginObject();
  w.field("version", 1);
  w.field("source", p.source);
  if (p.intrinsics) {
    w.key("intrinsics");
    w.beginObject();
    io::writeIntrinsicsFields(w, *p.intrinsics);
    w.endObject();
  }
  w.key("volume");
  w.beginObject();
  w.field("size", p.volume.size);
  w.field("voxels", p.volume.voxels);
  if (p.volume.pose) {
    w.key("pose");
    w.beginArray();
    for (float v : poseToTum(*p.volume.pose)) w.value(v);
    w.endArray();
  }
  w.endObject();
  w.field("poses", p.useGroundTruthPoses ? "ground_truth" : "tracked");
  w.key("mask");
  w.beginObject();
  w.field("depth_tolerance", p.mask.depthTolerance);
  w.field("floor_margin", p.mask.floorMargin);
  w.field("min_visible_fraction", p.mask.minVisibleFraction);
  w.field("live_points", p.mask.labelLivePoints);
  w.field("fill_gaps", p.mask.fillGaps);
  w.field("gap_neighbours", p.mask.gapNeighbours);
  w.field("live_support", p.mask.liveSupport);
  w.endObject();
  w.key("tracking");
  w.beginObject();
  w.field("photometric", p.tracking.photometricWeight);
  w.endObject();
  w.field("every", p.every);
  w.key("edits");
  w.beginArray();
  for (const BoxEdit& e : p.edits) {
    w.beginObject();
    w.field("first_frame", std::int64_t(e.firstFrame));
    if (e.kind == BoxEdit::Kind::Set) {
      w.key("box");
      writeWorldBox(w, e.box);
    } else {
      w.field("remove", e.removeId);
    }
    w.endObject();
  }
  w.endArray();
  w.endObject();
  return w.text();
}

AnnotationProject parseProjectJson(std::string_view text, const std::string& name) {
  const io::JsonDocument document = io::JsonDocument::parse(text, name);
  const io::JsonValue root = document.root();
  root.requireObject();
  root.requireOnlyKeys({"version", "source", "intrinsics", "volume", "poses", "mask", "tracking", "every", "edits"});
  if (root.field("version").int32() != 1) root.field("version").fail("must be 1");
  AnnotationProject p;
  p.source = root.field("source").string();
  if (auto k = root.optionalField("intrinsics")) {
    k->requireOnlyKeys({"fx", "fy", "cx", "cy", "width", "height"});
    Intrinsics in;
    in.fx = float(k->field("fx").positiveNumber());
    in.fy = float(k->field("fy").positiveNumber());
    in.cx = float(k->field("cx").number());
    in.cy = float(k->field("cy").number());
    in.width = k->field("width").int32(1, 65535);
    in.height = k->field("height").int32(1, 65535);
    p.intrinsics = in;
  }
  if (auto volume = root.optionalField("volume")) {
    volume->requireOnlyKeys({"size", "voxels", "pose"});
    if (auto size = volume->optionalField("size")) p.volume.size = float(size->positiveNumber());
    if (auto voxels = volume->optionalField("voxels")) p.volume.voxels = voxels->int32(16, 1024);
    if (auto pose = volume->optionalField("pose")) {
      const std::vector<double> v = pose->numbers(7);
      p.volume.pose = poseFromTum(float(v[0]), float(v[1]), float(v[2]), float(v[3]), float(v[4]), float(v[5]),
                                  float(v[6]), name + ": field \"" + pose->path() + "\"");
    }
  }
  if (auto poses = root.optionalField("poses")) {
    const std::string kind = poses->string();
    if (kind != "tracked" && kind != "ground_truth") poses->fail("must be \"tracked\" or \"ground_truth\"");
    p.useGroundTruthPoses = kind == "ground_truth";
  }
  if (auto mask = root.optionalField("mask")) {
    mask->requireOnlyKeys({"depth_tolerance", "floor_margin", "min_visible_fraction", "live_points", "fill_gaps",
                           "gap_neighbours", "live_support"});
    if (auto v = mask->optionalField("live_points")) p.mask.labelLivePoints = v->boolean();
    if (auto v = mask->optionalField("fill_gaps")) p.mask.fillGaps = v->boolean();
    if (auto v = mask->optionalField("gap_neighbours")) p.mask.gapNeighbours = v->int32(1, 8);
    if (auto v = mask->optionalField("live_support")) p.mask.liveSupport = v->boolean();
    if (auto v = mask->optionalField("depth_tolerance")) p.mask.depthTolerance = float(v->number());
    if (auto v = mask->optionalField("floor_margin")) p.mask.floorMargin = float(v->number());
    if (auto v = mask->optionalField("min_visible_fraction")) {
      p.mask.minVisibleFraction = float(v->number());
      if (!(p.mask.minVisibleFraction >= 0.0f && p.mask.minVisibleFraction <= 1.0f)) v->fail("must be in [0, 1]");
    }
    for (const char* key : {"depth_tolerance", "floor_margin"})
      if (auto v = mask->optionalField(key); v && v->number() < 0.0) v->fail("must be >= 0");
  }
  if (auto tracking = root.optionalField("tracking")) {
    tracking->requireOnlyKeys({"photometric"});
    if (auto v = tracking->optionalField("photometric")) {
      if (!(v->number() >= 0.0)) v->fail("must be >= 0");
      p.tracking.photometricWeight = float(v->number());
    }
  }
  if (auto every = root.optionalField("every")) p.every = every->int32(1, 1000000);
  if (auto edits = root.optionalField("edits")) {
    edits->requireArray();
    for (std::size_t i = 0; i < edits->size(); ++i) {
      const io::JsonValue e = edits->at(i);
      e.requireObject();
      e.requireOnlyKeys({"first_frame", "box", "remove"});
      BoxEdit edit;
      edit.firstFrame = e.field("first_frame").integer(0);
      const bool hasBox = e.has("box"), hasRemove = e.has("remove");
      if (hasBox == hasRemove) e.fail("needs exactly one of \"box\" and \"remove\"");
      if (hasBox) {
        edit.box = parseWorldBox(e.field("box"), name);
      } else {
        edit.kind = BoxEdit::Kind::Remove;
        edit.removeId = e.field("remove").int32(1, 65535);
      }
      p.edits.push_back(edit);
    }
  }
  p.validate(name);
  return p;
}

void writeProjectFile(const std::filesystem::path& path, const AnnotationProject& project) {
  io::writeFileAtomic(path, projectToJson(project));
}

AnnotationProject readProjectFile(const std::filesystem::path& path) {
  AnnotationProject p = parseProjectJson(io::readFileText(path), path.string());
  const std::filesystem::path source(p.source);
  if (!p.source.empty() && source.is_relative() && p.source != "openni")
    p.source = (path.parent_path() / source).lexically_normal().string();
  return p;
}

}  // namespace hf::annotate
