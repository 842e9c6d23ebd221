// BVH (Biovision hierarchy) reading and writing.
//
// Reading builds a Skeleton with EulerConvention::kFirstOutermost, identity axes and rest rotations, one joint per
// ROOT/JOINT in file order (a depth-first pre-order, so parents come first), channels in the order of CHANNELS,
// `offset` = OFFSET and `tip` = the End Site's OFFSET, else the common offset of the children (0 when they differ).
// Values become radians and metres (`lengthToMetres`: BVH has no unit; CMU and IMUSim files are in centimetres).
//
// Position channels: exporters disagree whether they add to the OFFSET or replace it. Blender, three.js and IMUSim
// (which wrote cmu/bvh/16_15.bvh, whose root OFFSET equals its first frame's position) read them as absolute, so
// that is the default; the Motion then stores t = channel - offset so that FK (offset + t) gives the channel value.
// The writer removes the ambiguity: it writes OFFSET 0 on every axis that has a position channel and absolute
// channel values, which both readings agree on.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "core/base/error.h"
#include "core/base/file_io.h"
#include "core/io/clip_io.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

enum class BvhPositions {
  kAbsolute,     // position channels give the joint's position in its parent frame (replace OFFSET): default
  kAddToOffset,  // position channels are added to OFFSET
};

struct BvhReadOptions {
  double lengthToMetres = 0.01;  // the file's length unit in metres (centimetres by default)
  BvhPositions positions = BvhPositions::kAbsolute;
};

// Parses BVH text. `fileName` is used in error messages only. Errors name file:line:column and what was expected.
Result<Clip> parseBvh(std::string_view text, const std::string& fileName, const BvhReadOptions& options = {});
Result<Clip> loadBvh(const std::filesystem::path& path, const BvhReadOptions& options = {});

struct BvhWriteOptions {
  double metresToUnit = 100.0;  // lengths are written in this unit per metre (centimetres by default)
  int decimals = 6;             // digits after the point for every value
};

// Writes a BVH-form skeleton (kFirstOutermost, identity axes and rests, no `l` channels: see asfToBvh in
// bvh_convert.h for ASF skeletons) and its motion. Joints are written depth-first; leaves get an End Site at their
// tip. Fails, without writing anything, on a skeleton or motion that BVH cannot hold.
Result<std::string> writeBvh(const Skeleton& skeleton, const Motion& motion, const BvhWriteOptions& options = {});
Status saveBvh(const std::filesystem::path& path, const Skeleton& skeleton, const Motion& motion,
               const BvhWriteOptions& options = {}, const WriteOptions& write = {});

// "Xposition" ... "Zrotation" for a translation or rotation channel; "" for kL.
std::string_view bvhChannelName(Channel c);

}  // namespace mm
