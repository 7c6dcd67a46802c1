#pragma once
// boxes.json belongs to the annotation stage (hf/annotate/BoxesFile.h); the generator
// writes it with the same functions, which hf::synth names here.

#include "hf/annotate/BoxesFile.h"

namespace hf::synth {

using annotate::WorldBox;
using annotate::boxesToJson;
using annotate::parseBoxesJson;
using annotate::readBoxesFile;
using annotate::writeBoxesFile;

}  // namespace hf::synth
