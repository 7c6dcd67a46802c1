// The detector's fast paths give exactly what the plain per-element maths gives: the
// branch-free walk is forest::traverse, the SIMD walk is the scalar walk, summed-area
// window sums are direct sums, and the CPU passes with per-thread sums give the grids
// and second-pass sums of the atomic passes that CUDA runs.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "DetectTestSupport.h"
#include "detect/DetectBackends.h"
#include "detect/DetectImpl.h"
#include "detect/ForestTables.h"
#include "detect/WalkSimd.h"
#include "hf/core/Random.h"
#include "hf/forest/FeatureImages.h"

namespace hf::detect {
namespace {

using kernels::u64;

/// A 200x150 frame: depth from 0.45 to 4.6 m in ramps and steps, holes, a patch of far
/// depth whose sums are large, and colour that varies per pixel.
void texturedFrame(Image<Rgb8>& color, Image<float>& depth) {
  const int w = 200, h = 150;
  color = Image<Rgb8>(w, h);
  depth = Image<float>(w, h);
  CounterRng rng(99, 1, 2);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float d = 0.45f + 3.0f * float(x) / float(w) + 0.5f * float((y / 20) % 3);
      if ((x / 13 + y / 17) % 7 == 0) d = 0.0f;  // holes
      if (x > 150 && y > 100) d = 4.6f;          // far block
      if (rng.below(50) == 0) d = 0.0f;          // speckle
      depth(x, y) = d;
      color(x, y) = Rgb8{std::uint8_t(rng.below(256)), std::uint8_t((x * 7 + y) % 256), std::uint8_t(y % 256)};
    }
}

bool sameFloat(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

forest::Feature randomFeature(CounterRng& rng) {
  forest::Feature f;
  const bool colour = rng.below(2) == 1;
  f.type = colour ? forest::FeatureType::Colour : forest::FeatureType::Depth;
  f.channel1 = colour ? std::uint8_t(rng.below(3)) : 0;
  f.channel2 = colour ? std::uint8_t(rng.below(3)) : 0;
  // Offsets far enough to leave the image, regions from one pixel to large ones.
  f.offset1x = std::int16_t(rng.between(-300, 300));
  f.offset1y = std::int16_t(rng.between(-300, 300));
  f.offset2x = std::int16_t(rng.between(-300, 300));
  f.offset2y = std::int16_t(rng.between(-300, 300));
  f.region1x = std::int16_t(rng.between(0, rng.below(4) == 0 ? 200 : 6));
  f.region1y = std::int16_t(rng.between(0, rng.below(4) == 0 ? 200 : 6));
  f.region2x = std::int16_t(rng.between(0, 6));
  f.region2y = std::int16_t(rng.between(0, 6));
  return f;
}

TEST(WalkKernels, ResponseIsTheForestsFeatureResponseBitForBit) {
  Image<Rgb8> color;
  Image<float> depth;
  texturedFrame(color, depth);
  CounterRng rng(5, 6, 7);
  long nan = 0, compared = 0;
  for (const bool lab : {false, true}) {
    forest::FeatureImageOptions options;
    options.useCIELab = lab;
    const forest::FeatureImages images = forest::computeFeatureImages(color.view(), depth.view(), options);
    for (int k = 0; k < 3000; ++k) {
      forest::Tree tree;
      tree.classCount = 2;
      forest::TreeNode root, a, b;
      root.left = 1;
      root.feature = randomFeature(rng);
      a.depth = b.depth = 2;
      tree.nodes = {root, a, b};
      const kernels::WalkNode node = kernels::walkNodesOf(tree, 2)[0];
      for (int j = 0; j < 20; ++j) {
        const int x = int(rng.below(200)), y = int(rng.below(150));
        const float d = images.depth()(x, y);
        if (!(d > 0.0f)) continue;
        const float inv = forest::exact::div(1.0f, d);
        const float expected = forest::featureResponseInverseDepth(images.view(), root.feature, x, y, inv);
        const float got = kernels::walkResponse(node, images.view(), x, y, inv);
        ASSERT_TRUE(sameFloat(expected, got))
            << "feature " << k << " at (" << x << ", " << y << "): " << expected << " vs " << got;
        nan += std::isnan(expected);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 50000);
  EXPECT_GT(nan, 100);  // the NaN cases (outside the image, regions without depth) are covered
}

TEST(WalkKernels, WalkEndsWhereForestTraverseEnds) {
  Image<Rgb8> color;
  Image<float> depth;
  texturedFrame(color, depth);
  const forest::FeatureImages images = forest::computeFeatureImages(color.view(), depth.view(), {});
  const forest::Tree tree = test::randomTree(3, 12, 8);
  for (const int maxDepth : {12, 7, 1}) {
    const std::vector<kernels::WalkNode> nodes = kernels::walkNodesOf(tree, maxDepth);
    for (int y = 0; y < 150; y += 3)
      for (int x = 0; x < 200; ++x) {
        const float d = images.depth()(x, y);
        if (!(d > 0.0f)) continue;
        ASSERT_EQ(kernels::walkTree(nodes.data(), images.view(), x, y, d),
                  forest::traverse(tree.view(), images.view(), x, y, d, maxDepth))
            << "(" << x << ", " << y << ") depth " << maxDepth;
      }
  }
}

TEST(WalkKernels, SimdWalkReachesTheScalarWalksNodes) {
  if (!detail::cpuHasSimdWalk()) GTEST_SKIP() << "no AVX2 on this CPU";
  Image<Rgb8> color;
  Image<float> depth;
  texturedFrame(color, depth);
  for (const bool lab : {false, true}) {
    forest::FeatureImageOptions options;
    options.useCIELab = lab;
    const forest::FeatureImages images = forest::computeFeatureImages(color.view(), depth.view(), options);
    // The SIMD walk reads 64 bits at a corner's plane: give the planes one more word.
    const auto source = images.planes();
    std::vector<std::uint32_t> planes(source.begin(), source.end());
    planes.push_back(0);
    forest::FeatureImagesView view = images.view();
    view.planes = planes.data();
    const forest::Tree tree = test::randomTree(4, 14, 8);
    const std::vector<kernels::WalkNode> nodes = kernels::walkNodesOf(tree, 14);
    long walked = 0;
    for (int y = 0; y < 150; ++y)
      for (int x0 = 0; x0 + detail::kSimdLanes <= 200; x0 += detail::kSimdLanes) {
        int xs[detail::kSimdLanes], got[detail::kSimdLanes];
        float ds[detail::kSimdLanes];
        for (int l = 0; l < detail::kSimdLanes; ++l) {
          xs[l] = x0 + l;
          ds[l] = view.depthAt(xs[l], y);
        }
        detail::walkLanesSimd(nodes.data(), view, xs, y, ds, got);
        for (int l = 0; l < detail::kSimdLanes; ++l) {
          if (!(ds[l] > 0.0f)) continue;
          ASSERT_EQ(got[l], kernels::walkTree(nodes.data(), view, xs[l], y, ds[l])) << "(" << xs[l] << ", " << y << ")";
          ++walked;
        }
      }
    EXPECT_GT(walked, 20000);
  }
}

TEST(MeanShiftKernels, SummedAreaWindowSumsAreTheDirectSums) {
  HoughGeometry g;
  g.nx = 37;
  g.ny = 23;
  g.nz = 19;
  std::vector<u64> grid(std::size_t(g.cellCount()), 0);
  CounterRng rng(11, 12, 13);
  for (u64& m : grid)
    if (rng.below(5) == 0) m = u64(rng.below(1u << 30)) << rng.below(20);  // sparse, some large
  std::vector<u64> sat(std::size_t(kernels::satCornerCount(g)) * kernels::kSatChannels, 0);
  detail::summedAreaCpu(grid.data(), g, sat.data());
  u64 total = 0;
  for (u64 m : grid) total += m;
  EXPECT_EQ(kernels::gridTotal(sat.data(), g), total);
  for (int k = 0; k < 400; ++k) {
    const int cx = int(rng.below(std::uint32_t(g.nx))), cy = int(rng.below(std::uint32_t(g.ny))),
              cz = int(rng.below(std::uint32_t(g.nz))), r = int(rng.below(7));
    kernels::WindowSums direct;
    for (int z = std::max(0, cz - r); z <= std::min(g.nz - 1, cz + r); ++z)
      for (int y = std::max(0, cy - r); y <= std::min(g.ny - 1, cy + r); ++y)
        for (int x = std::max(0, cx - r); x <= std::min(g.nx - 1, cx + r); ++x) {
          const u64 m = grid[std::size_t(cellIndex(g, x, y, z))];
          direct.m += m;
          direct.mx += m * u64(x);
          direct.my += m * u64(y);
          direct.mz += m * u64(z);
        }
    const kernels::WindowSums s = kernels::windowSums(sat.data(), g, cx, cy, cz, r);
    ASSERT_EQ(s.m, direct.m) << k;
    ASSERT_EQ(s.mx, direct.mx) << k;
    ASSERT_EQ(s.my, direct.my) << k;
    ASSERT_EQ(s.mz, direct.mz) << k;
  }
}

/// A forest of random deep trees on the textured frame, with what the CPU passes need.
struct RandomForestFrame {
  RandomForestFrame() {
    texturedFrame(color, depth);
    images = forest::computeFeatureImages(color.view(), depth.view(), {});
    planes.assign(images.planes().begin(), images.planes().end());
    planes.push_back(0);  // the SIMD walk's extra word
    view = images.view();
    view.planes = planes.data();
    for (int t = 0; t < 3; ++t) trees.push_back(test::randomTree(t, 12, 24));
    for (const forest::Tree& tree : trees) tables.push_back(forestTablesOf(tree, 12));
    forestView.treeCount = int(trees.size());
    for (std::size_t t = 0; t < trees.size(); ++t) {
      forestView.trees[t] = trees[t].view();
      forestView.totals[t] = tables[t].view();
    }
    p.grid.width = 200;
    p.grid.height = 150;
    p.grid.cx = 99.5f;
    p.grid.cy = 74.5f;
    p.grid.fx = p.grid.fy = 160.0f;
    p.grid.nx = 50;
    p.grid.ny = 40;
    p.cells = cellMapOf(p.grid);
    p.stridedWidth = 200;
    p.stridedHeight = 150;
  }
  Image<Rgb8> color;
  Image<float> depth;
  forest::FeatureImages images;
  std::vector<std::uint32_t> planes;
  forest::FeatureImagesView view;
  std::vector<forest::Tree> trees;
  std::vector<ForestTables> tables;
  kernels::ForestView forestView;
  kernels::VoteParams p;
};

TEST(DetectCpu, OwnGridsAndSimdWalkGiveTheAtomicPassesVotes) {
  RandomForestFrame f;
  const std::size_t elements = std::size_t(f.p.pixelsPerTree()) * f.trees.size();
  std::vector<std::int32_t> reachedAtomic(elements), reached(elements);
  std::vector<u64> atomicGrid(std::size_t(f.p.grid.cellCount()), 0);
  detail::voteImpl<Backend::Cpu>(f.forestView, f.view, f.p, reachedAtomic.data(), atomicGrid.data());
  u64 total = 0;
  for (u64 m : atomicGrid) total += m;
  ASSERT_GT(total, 0u);
  for (const bool simd : {false, true}) {
    if (simd && !detail::cpuHasSimdWalk()) continue;
    detail::CpuVoteScratch scratch;
    scratch.simd = simd;
    std::vector<u64> grid(atomicGrid.size(), 12345);  // voteCpu zeroes it
    for (int frame = 0; frame < 2; ++frame) {         // the own grids must be left zero for the next frame
      detail::voteCpu(f.forestView, f.view, f.p, reached.data(), grid.data(), scratch);
      EXPECT_EQ(reached, reachedAtomic) << "simd " << simd;
      EXPECT_EQ(grid, atomicGrid) << "simd " << simd << ", frame " << frame;
    }
  }
}

TEST(DetectCpu, SecondPassWithOwnSumsIsTheAtomicPass) {
  RandomForestFrame f;
  const std::size_t elements = std::size_t(f.p.pixelsPerTree()) * f.trees.size();
  std::vector<std::int32_t> reached(elements);
  std::vector<u64> grid(std::size_t(f.p.grid.cellCount()), 0);
  detail::voteImpl<Backend::Cpu>(f.forestView, f.view, f.p, reached.data(), grid.data());
  std::vector<kernels::RegionKernel> regions;
  for (int k = 0; k < 5; ++k) {
    kernels::RegionKernel cube;
    cube.kind = 0;
    cube.cx = 10 + 7 * k;
    cube.cy = 20;
    cube.cz = 30 + 5 * k;
    cube.r = 4;
    float x, y, z;
    pointAt(f.p.grid, cube.cx + 0.5f, cube.cy + 0.5f, cube.cz + 0.5f, x, y, z);
    cube.boundX = x;
    cube.boundY = y;
    cube.boundZ = z;
    cube.boundRadius = 0.5f;
    regions.push_back(cube);
    kernels::RegionKernel sphere;
    sphere.kind = 1;
    sphere.x = sphere.boundX = x;
    sphere.y = sphere.boundY = y;
    sphere.z = sphere.boundZ = z;
    sphere.radius2 = 0.09f;
    sphere.boundRadius = 0.3f;
    regions.push_back(sphere);
  }
  const int R = int(regions.size()), C = 4, M = 1331;
  for (const bool perClass : {false, true}) {
    const std::size_t L = perClass ? std::size_t(C) : 1;
    std::vector<u64> massA(std::size_t(R), 0), classA(std::size_t(R) * C, 0), orientationA(std::size_t(R) * L * M, 0);
    std::vector<u64> mass = massA, classes = classA, orientations = orientationA;
    detail::retrieveImpl<Backend::Cpu>(f.forestView, f.view, f.p, reached.data(), regions.data(), R, C, M, perClass,
                                       massA.data(), classA.data(), orientationA.data());
    detail::retrieveCpu(f.forestView, f.view, f.p, reached.data(), regions.data(), R, C, M, perClass, mass.data(),
                        classes.data(), orientations.data());
    for (int r = 0; r < R; ++r) EXPECT_GT(massA[std::size_t(r)], 0u) << "region " << r;
    u64 orientationMass = 0;
    for (u64 v : orientationA) orientationMass += v;
    EXPECT_GT(orientationMass, 0u);
    EXPECT_EQ(mass, massA);
    EXPECT_EQ(classes, classA);
    EXPECT_EQ(orientations, orientationA) << "per class " << perClass;
  }
}

}  // namespace
}  // namespace hf::detect
