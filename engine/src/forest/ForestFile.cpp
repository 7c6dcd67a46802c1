#include "hf/forest/ForestFile.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <optional>
#include <set>
#include <unistd.h>

#include "hf/core/Error.h"
#include "hf/core/NumberedName.h"
#include "hf/forest/TrainingSchema.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/Json.h"
#include "hf/io/ParameterJson.h"

namespace hf::forest {

namespace {

constexpr const char* kFormat = "houghfusion-tree";
constexpr int kVersion = 1;

void writeRange(io::JsonWriter& w, const std::vector<std::uint32_t>& bins, const std::vector<std::uint32_t>& counts,
                std::uint32_t begin, std::uint32_t end) {
  w.beginArray();
  for (std::uint32_t e = begin; e < end; ++e) {
    w.value(std::int64_t(bins[e]));
    w.value(std::int64_t(counts[e]));
  }
  w.endArray();
}

void readRange(const io::JsonValue& v, std::vector<std::uint32_t>& begin, std::vector<std::uint32_t>& bins,
               std::vector<std::uint32_t>& counts) {
  v.requireArray();
  if (v.size() % 2 != 0) v.fail("must hold bin, count pairs (an even number of integers)");
  for (std::size_t i = 0; i < v.size(); i += 2) {
    bins.push_back(std::uint32_t(v.at(i).integer(0, UINT32_MAX)));
    counts.push_back(std::uint32_t(v.at(i + 1).integer(1, UINT32_MAX)));
  }
  begin.push_back(std::uint32_t(bins.size()));
}

std::string gzipCompress(const std::string& text) {
  z_stream s{};
  if (deflateInit2(&s, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw Error("zlib: deflateInit2 failed");
  std::string out(deflateBound(&s, uLong(text.size())) + 64, '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  s.avail_in = uInt(text.size());
  s.next_out = reinterpret_cast<Bytef*>(out.data());
  s.avail_out = uInt(out.size());
  const int rc = deflate(&s, Z_FINISH);
  const std::size_t produced = s.total_out;
  deflateEnd(&s);
  if (rc != Z_STREAM_END) throw Error("zlib: compressing a tree failed");
  out.resize(produced);
  return out;
}

std::string gzipDecompress(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  z_stream s{};
  if (inflateInit2(&s, 15 + 32) != Z_OK) throw Error(name + ": zlib inflateInit2 failed");
  s.next_in = const_cast<Bytef*>(bytes.data());
  s.avail_in = uInt(bytes.size());
  std::string out;
  char buffer[1 << 16];
  int rc = Z_OK;
  while (rc == Z_OK) {
    s.next_out = reinterpret_cast<Bytef*>(buffer);
    s.avail_out = sizeof buffer;
    rc = inflate(&s, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - s.avail_out);
    if (rc == Z_BUF_ERROR && s.avail_in == 0) break;
  }
  const std::string reason = s.msg ? s.msg : "";
  inflateEnd(&s);
  if (rc == Z_STREAM_END) return out;
  if (rc == Z_BUF_ERROR || rc == Z_OK)
    throw Error(name + ": truncated gzip data (the file ends before the compressed tree does)");
  throw Error(name + ": not a valid gzip file" + (reason.empty() ? "" : " (" + reason + ")"));
}

}  // namespace

std::string treeToJson(const Tree& tree) {
  io::JsonWriter w;
  w.beginObject();
  w.field("format", kFormat);
  w.field("version", kVersion);
  w.field("tree", tree.index);
  w.field("classCount", tree.classCount);
  w.key("parameters");
  io::writeParameters(w, trainingSchema(), tree.parameters);
  w.key("voteCube");
  w.beginObject();
  w.field("bins", tree.parameters.voteCube.bins);
  w.field("size_m", tree.parameters.voteCube.size);
  w.endObject();
  w.key("orientation");
  w.beginObject();
  w.field("bins", tree.parameters.orientation.bins);
  w.endObject();
  w.key("nodes");
  w.beginArray();
  for (const TreeNode& n : tree.nodes) {
    const Feature& f = n.feature;
    w.beginArray();
    w.value(n.depth);
    w.value(n.left);
    w.value(n.statistics);
    w.value(n.threshold);
    for (int v : {int(f.type), int(f.channel1), int(f.channel2), int(f.offset1x), int(f.offset1y), int(f.region1x),
                  int(f.region1y), int(f.offset2x), int(f.offset2y), int(f.region2x), int(f.region2y)})
      w.value(v);
    w.endArray();
  }
  w.endArray();
  w.key("statistics");
  w.beginArray();
  for (int s = 0; s < tree.statisticsCount(); ++s) {
    w.beginObject();
    w.key("classes");
    w.beginArray();
    for (int c = 0; c < tree.classCount; ++c) w.value(std::int64_t(tree.classCounts[std::size_t(s) * tree.classCount + c]));
    w.endArray();
    w.key("votes");
    writeRange(w, tree.voteBin, tree.voteCount, tree.voteBegin[std::size_t(s)], tree.voteBegin[std::size_t(s) + 1]);
    w.key("orientations");
    writeRange(w, tree.orientationBin, tree.orientationCount, tree.orientationBegin[std::size_t(s)],
               tree.orientationBegin[std::size_t(s) + 1]);
    w.endObject();
  }
  w.endArray();
  w.endObject();
  return w.text();
}

Tree treeFromJson(std::string_view text, const std::string& name) {
  const io::JsonDocument doc = io::JsonDocument::parse(text, name);
  const io::JsonValue root = doc.root();
  root.requireObject();
  if (!root.has("format") || !root.field("format").isString() || root.field("format").string() != kFormat)
    throw Error(name + ": not a HoughFusion tree file (\"format\" must be \"" + kFormat + "\")");
  const int version = root.field("version").int32();
  if (version != kVersion)
    throw Error(name + ": tree file version " + std::to_string(version) + " is not supported (this build reads " +
                std::to_string(kVersion) + ")");
  root.requireOnlyKeys({"format", "version", "tree", "classCount", "parameters", "voteCube", "orientation", "nodes",
                        "statistics"});
  Tree tree;
  tree.index = root.field("tree").int32(0);
  tree.classCount = root.field("classCount").int32(1, 256);
  tree.parameters = io::readParameters(root.field("parameters"), trainingSchema(), TrainingParameters(),
                                       io::MissingParameters::Refuse);
  const io::JsonValue cube = root.field("voteCube");
  cube.requireOnlyKeys({"bins", "size_m"});
  if (cube.field("bins").int32() != tree.parameters.voteCube.bins ||
      float(cube.field("size_m").number()) != tree.parameters.voteCube.size)
    cube.fail("disagrees with parameters.voteBins / voteCubeSize");
  const io::JsonValue orientation = root.field("orientation");
  orientation.requireOnlyKeys({"bins"});
  if (orientation.field("bins").int32() != tree.parameters.orientation.bins)
    orientation.fail("disagrees with parameters.orientationBins");

  const io::JsonValue nodes = root.field("nodes");
  nodes.requireArray();
  tree.nodes.reserve(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const io::JsonValue n = nodes.at(i);
    n.requireArray();
    if (n.size() != 15) n.fail("must hold 15 numbers (depth, left, statistics, threshold, 11 feature values)");
    TreeNode node;
    node.depth = n.at(0).int32(1, 64);
    node.left = n.at(1).int32(-1);
    node.statistics = n.at(2).int32(-1);
    node.threshold = float(n.at(3).number());
    Feature& f = node.feature;
    f.type = FeatureType(n.at(4).int32(0, 1));
    f.channel1 = std::uint8_t(n.at(5).int32(0, 2));
    f.channel2 = std::uint8_t(n.at(6).int32(0, 2));
    std::int16_t* values[] = {&f.offset1x, &f.offset1y, &f.region1x, &f.region1y,
                              &f.offset2x, &f.offset2y, &f.region2x, &f.region2y};
    for (int k = 0; k < 8; ++k) *values[k] = std::int16_t(n.at(std::size_t(7 + k)).int32(-32768, 32767));
    tree.nodes.push_back(node);
  }
  const io::JsonValue stats = root.field("statistics");
  stats.requireArray();
  for (std::size_t s = 0; s < stats.size(); ++s) {
    const io::JsonValue st = stats.at(s);
    st.requireObject();
    st.requireOnlyKeys({"classes", "votes", "orientations"});
    const io::JsonValue classes = st.field("classes");
    classes.requireArray();
    if (classes.size() != std::size_t(tree.classCount))
      classes.fail("must hold " + std::to_string(tree.classCount) + " counts (classCount)");
    for (std::size_t c = 0; c < classes.size(); ++c)
      tree.classCounts.push_back(std::uint32_t(classes.at(c).integer(0, UINT32_MAX)));
    readRange(st.field("votes"), tree.voteBegin, tree.voteBin, tree.voteCount);
    readRange(st.field("orientations"), tree.orientationBegin, tree.orientationBin, tree.orientationCount);
  }
  tree.validate(name);
  return tree;
}

void writeTreeFile(const std::filesystem::path& path, const Tree& tree) {
  io::writeFileAtomic(path, gzipCompress(treeToJson(tree)));
}

Tree readTreeFile(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = io::readFileBytes(path);
  const std::string name = path.string();
  HF_REQUIRE(!bytes.empty(), name + ": empty file, not a tree");
  const bool gz = bytes.size() >= 2 && bytes[0] == 0x1f && bytes[1] == 0x8b;
  if (gz) return treeFromJson(gzipDecompress(bytes, name), name);
  return treeFromJson(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), name);
}

std::string treeFileName(int index) { return "tree-" + std::to_string(index) + ".json.gz"; }

void writeForest(const std::filesystem::path& folder, const std::vector<Tree>& trees) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  HF_REQUIRE(!ec && std::filesystem::is_directory(folder),
             "cannot create the output folder " + folder.string() + ": " + ec.message());
  // Serialising and compressing are most of the time (~85 ms a Standard tree): trees in
  // parallel, then the files written one by one in order, each atomically, so a failure
  // names the first tree that failed and leaves the files before it written.
  std::vector<std::string> bytes(trees.size());
  std::vector<std::exception_ptr> errors(trees.size());
  const long n = long(trees.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long i = 0; i < n; ++i) {
    try {
      bytes[std::size_t(i)] = gzipCompress(treeToJson(trees[std::size_t(i)]));
    } catch (...) {
      errors[std::size_t(i)] = std::current_exception();
    }
  }
  for (std::size_t i = 0; i < trees.size(); ++i) {
    if (errors[i]) std::rethrow_exception(errors[i]);
    io::writeFileAtomic(folder / treeFileName(trees[i].index), bytes[i]);
  }
}

namespace {

/// `folder` as an absolute path without a trailing separator or ".", so that its name
/// and its parent are the folder's own.
std::filesystem::path folderPath(const std::filesystem::path& folder) {
  std::filesystem::path path = std::filesystem::absolute(folder).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  return path;
}

void moveFile(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec) throw IoError("cannot move " + from.string() + " to " + to.string() + ": " + ec.message());
}

}  // namespace

std::filesystem::path stagingFolder(const std::filesystem::path& folder) {
  const std::filesystem::path target = folderPath(folder);
  std::string name = ".";
  name += target.filename().string();
  name += ".staging-" + std::to_string(::getpid());
  return target.parent_path() / name;
}

void replaceForest(const std::filesystem::path& folder, const std::vector<Tree>& trees) {
  const std::filesystem::path target = folderPath(folder);
  const std::filesystem::path staging = stagingFolder(folder);
  HF_REQUIRE(!std::filesystem::exists(target) || std::filesystem::is_directory(target),
             "cannot write the forest to " + target.string() + ": it exists and is not a folder");
  std::error_code ec;
  std::filesystem::remove_all(staging, ec);  // left by a process of the same id that died
  try {
    writeForest(staging, trees);
    if (!std::filesystem::exists(target)) {
      moveFile(staging, target);
      return;
    }
    // An existing folder keeps its other files. The trees move in one by one (each move
    // atomic), then its tree files that are not part of the new forest go, so that
    // reading the folder gives exactly the new forest.
    std::set<std::string> names;
    for (const Tree& t : trees) names.insert(treeFileName(t.index));
    for (const std::string& name : names) moveFile(staging / name, target / name);
    std::vector<std::filesystem::path> stale;
    for (const auto& e : std::filesystem::directory_iterator(target)) {
      const std::string name = e.path().filename().string();
      if (numberInName(name, "tree-", ".json.gz") && !names.count(name)) stale.push_back(e.path());
    }
    for (const auto& path : stale) std::filesystem::remove(path, ec);
    std::filesystem::remove_all(staging, ec);
  } catch (...) {
    std::filesystem::remove_all(staging, ec);
    throw;
  }
}

std::vector<Tree> readForest(const std::vector<std::filesystem::path>& filesOrFolder) {
  std::vector<std::filesystem::path> files;
  for (const auto& p : filesOrFolder) {
    if (std::filesystem::is_directory(p)) {
      std::vector<std::pair<long long, std::filesystem::path>> found;
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        const std::optional<long long> n = numberInName(e.path().filename().string(), "tree-", ".json.gz");
        if (n) found.emplace_back(*n, e.path());
      }
      HF_REQUIRE(!found.empty(), p.string() + ": no tree-<n>.json.gz files in this folder");
      std::sort(found.begin(), found.end());
      for (auto& f : found) files.push_back(f.second);
    } else {
      files.push_back(p);
    }
  }
  HF_REQUIRE(!files.empty(), "readForest: no tree files given");
  std::vector<Tree> trees;
  for (const auto& f : files) trees.push_back(readTreeFile(f));
  for (const Tree& t : trees)
    HF_REQUIRE(t.classCount == trees.front().classCount,
               "the trees disagree on the number of classes (" + std::to_string(t.classCount) + " vs " +
                   std::to_string(trees.front().classCount) + "); they are not one forest");
  return trees;
}

}  // namespace hf::forest
