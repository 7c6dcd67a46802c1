#pragma once
// Procedural geometry: boxes, cylinders/frusta and spheres with outward normals and
// texture coordinates in metres, and whole models built from them (three chair shapes
// and room clutter), so every preset and test runs without model files.
//
// Procedural models are built in their object frame: metres, z up, base on z = 0,
// the front (the side one sits down from, for chairs) facing +x.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "hf/synth/Mesh.h"

namespace hf::synth {

/// The box [lo, hi] (metres), 24 vertices with face normals; texture coordinates are
/// the face-plane coordinates divided by `uvMetres`.
Mesh makeBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const Material& material, float uvMetres = 1.0f);
/// A capped frustum from `base` (radius r0) to `top` (radius r1), metres, with smooth
/// side normals and `segments` facets around (>= 3); r0 = r1 gives a cylinder.
Mesh makeFrustum(const Eigen::Vector3f& base, const Eigen::Vector3f& top, float r0, float r1, int segments,
                 const Material& material, float uvMetres = 1.0f);
/// A UV sphere (metres) with `segments` facets around (>= 3) and segments / 2 rings.
Mesh makeSphere(const Eigen::Vector3f& centre, float radius, int segments, const Material& material,
                float uvMetres = 1.0f);

/// Names accepted by makeProceduralModel, in documentation order.
const std::vector<std::string>& proceduralModelNames();
/// True when `name` is one of proceduralModelNames().
bool isProceduralModel(const std::string& name);
/// A procedural model in its object frame; `detail` is the facet count of round parts
/// (>= 3), `seed` varies colours and small parts. Throws hf::Error for an unknown name.
Mesh makeProceduralModel(const std::string& name, int detail = 16, std::uint64_t seed = 1);

}  // namespace hf::synth
