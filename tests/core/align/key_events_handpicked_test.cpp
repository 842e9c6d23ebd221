// Key events (key_events.h) on real HDM05 grabHighR clips against frames picked by hand: where the right hand
// arrives at the shelf and where it leaves it, and the spread of those two events over the clips.
//
// How the frames were picked: each clip was loaded as the model build does (ASF/AMC at 120 Hz, then preprocess
// with filter, normalisation and resampling to 30 Hz), and the height (world Y, metres) of the right hand's segment
// tip ('rhand' column of jointTips, as key_events.cpp uses) was printed per frame and read by eye. Every clip rises
// about 0.7-0.8 m, settles near shelf height (often a small first maximum, then a dip of 2-8 cm while the object
// is grasped, then a second maximum as it is lifted off), and falls back. Arrival: the first frame of the knee
// where the steep rise (2-5 cm a frame) has flattened out, read as the first frame within 1 cm of the height the
// hand first settles at. Leaving: the last frame before the steep fall, read as the last frame within 1 cm of the
// final maximum before the hand drops. These readings do not use the detector's threshold (a quarter of the
// height range from the clip's highest frame) and were made before the detector's output was looked at.
//
// What was found: the detector's "gets high" comes 4-8 frames before the picked arrival and its "leaves high"
// 3-5 frames after the picked leaving, on every clip: a quarter of a 0.7-0.8 m range reaches down the steep
// flanks. That is the event key_events.h defines (entering and leaving the top quarter of the range), not the
// knee an annotator sees; what an alignment measure needs is that it marks the same phase of the reach in every
// clip. So the first test checks the side and the consistency of the offset, the second that the spread of the
// detected events is the spread of the hand-picked frames.
#include "core/align/key_events.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "core/io/clip_io.h"
#include "core/preprocess/preprocess.h"
#include "support/test_data.h"

namespace mm {
namespace {

struct HandpickedClip {
  const char* actor;
  const char* take;
  int frames;   // at 30 Hz after preprocessing
  int arrives;  // hand-picked "right hand gets high"
  int leaves;   // hand-picked "right hand leaves high"
};

// Right hand tip height (m) around the picked frames, frame:height.
constexpr HandpickedClip kHandpickedClips[] = {
    // rise 18:1.617 19:1.629 20:1.638 21:1.643 22:1.646, settles 25:1.651; top 46:1.673 47:1.670 48:1.657 49:1.635
    {"bd", "001", 64, 21, 47},
    // rise 20:1.629 21:1.641 22:1.650 23:1.654, settles 24:1.655; top 40:1.685 41:1.677 42:1.657 43:1.625
    {"bd", "002", 62, 22, 41},
    // rise 17:1.666 18:1.684 19:1.693 20:1.696, settles 21:1.696; top 40:1.802 41:1.798 42:1.775 43:1.729
    {"bk", "005", 56, 19, 41},
    // rise 22:1.612 23:1.630 24:1.641, settles 25:1.645; top 41:1.653 42:1.653 43:1.646 44:1.633 45:1.615
    {"dg", "011", 64, 24, 43},
    // rise 24:1.646 25:1.658 26:1.666 27:1.671, settles 28:1.671; top 47:1.663 48:1.658 49:1.642 50:1.616
    {"mm", "017", 63, 26, 48},
    // rise 15:1.677 16:1.696 17:1.707, settles 18:1.711; top 34:1.697 35:1.702 36:1.691 37:1.668 38:1.631
    {"tr", "023", 57, 17, 35},
};

// At the knee the hand still moves about 0.5-1 cm a frame, so the picked frame is uncertain by about one frame
// either way, and so is the frame where the rising flank crosses the detector's threshold; with a frame for the
// flank's slope, which differs between clips, each clip's offset (detected - picked) stays within 3 frames (0.1 s
// at 30 Hz) of the clips' mean offset when the detector marks the same phase in every clip.
constexpr double kHandpickedPhaseTolerance = 3.0;
// The population standard deviation of the fractions moves by at most the RMS of the per-clip shifts; an
// annotator's +-1 frame on each clip is about 0.8 frame RMS, 0.015 of a ~60-frame timeline.
constexpr double kHandpickedSpreadTolerance = 0.015;

constexpr const char* kHandpickedArrives = "right hand gets high";
constexpr const char* kHandpickedLeaves = "right hand leaves high";

// The clip as the model build sees it: 120 Hz AMC, filtered, normalised, resampled to 30 Hz.
Result<Clip> handpickedLoad(const HandpickedClip& c) {
  const std::filesystem::path root = test::dataRoot() / "hdm05";
  const std::string actor = c.actor;
  Result<Clip> clip = loadAsfAmc(root / "asf" / ("HDM_" + actor + ".asf"),
                                 root / "amc" / "grabHighR" / ("HDM_" + actor + "_grabHighR_" + c.take + "_120.amc"));
  if (!clip) return clip;
  Result<Motion> motion = preprocess(clip->skeleton, clip->motion, PreprocessOptions{});
  if (!motion) return motion.error();
  clip->motion = std::move(motion).value();
  return clip;
}

int handpickedFrameOf(const std::vector<KeyEvent>& events, const std::string& name) {
  for (const KeyEvent& e : events)
    if (e.name == name) return e.frame;
  return -1;
}

// Population standard deviation (divided by the count) of frame / (frames - 1) over the hand-picked clips.
double handpickedSpread(int HandpickedClip::*frame) {
  std::vector<double> fractions;
  for (const HandpickedClip& c : kHandpickedClips) fractions.push_back(c.*frame / static_cast<double>(c.frames - 1));
  double mean = 0.0, squares = 0.0;
  for (double f : fractions) mean += f / static_cast<double>(fractions.size());
  for (double f : fractions) squares += (f - mean) * (f - mean);
  return std::sqrt(squares / static_cast<double>(fractions.size()));
}

// The detector's events of every clip, with their frame counts; fails the test (empty result) on a load error.
struct HandpickedDetected {
  std::vector<std::vector<KeyEvent>> events;
  std::vector<int> frames;
};
HandpickedDetected handpickedDetect() {
  HandpickedDetected out;
  for (const HandpickedClip& c : kHandpickedClips) {
    Result<Clip> clip = handpickedLoad(c);
    EXPECT_TRUE(clip.ok()) << c.actor << " " << c.take << ": " << clip.error().what();
    if (!clip) return {};
    // The picked frames belong to this timeline: a change of preprocessing would move them.
    EXPECT_EQ(clip->motion.frameCount(), c.frames) << c.actor << " " << c.take;
    EXPECT_EQ(clip->motion.fps, 30.0);
    Result<std::vector<KeyEvent>> events = findKeyEvents(clip->skeleton, clip->motion);
    EXPECT_TRUE(events.ok()) << c.actor << " " << c.take << ": " << events.error().what();
    if (!events) return {};
    out.events.push_back(std::move(events).value());
    out.frames.push_back(static_cast<int>(clip->motion.frameCount()));
  }
  return out;
}

TEST(KeyEventsHandPicked, RightHandEntersAndLeavesTheTopAtTheSamePhaseOfEveryReach) {
  MM_REQUIRE_DATA();
  const HandpickedDetected d = handpickedDetect();
  ASSERT_EQ(d.events.size(), std::size(kHandpickedClips));
  std::vector<int> arriveOffset, leaveOffset;
  for (size_t k = 0; k < d.events.size(); ++k) {
    const HandpickedClip& c = kHandpickedClips[k];
    const int arrives = handpickedFrameOf(d.events[k], kHandpickedArrives);
    const int leaves = handpickedFrameOf(d.events[k], kHandpickedLeaves);
    std::printf("HDM_%s_grabHighR_%s (%d frames): gets high %d (hand-picked %d), leaves high %d (hand-picked %d)\n",
                c.actor, c.take, c.frames, arrives, c.arrives, leaves, c.leaves);
    ASSERT_GE(arrives, 0) << c.actor << " " << c.take << ": no '" << kHandpickedArrives << "'";
    ASSERT_GE(leaves, 0) << c.actor << " " << c.take << ": no '" << kHandpickedLeaves << "'";
    // The top quarter of the range is entered on the rise before the hand settles and left after it drops.
    EXPECT_LE(arrives, c.arrives) << c.actor << " " << c.take;
    EXPECT_GE(leaves, c.leaves) << c.actor << " " << c.take;
    arriveOffset.push_back(arrives - c.arrives);
    leaveOffset.push_back(leaves - c.leaves);
  }
  for (const std::vector<int>* offsets : {&arriveOffset, &leaveOffset}) {
    double mean = 0.0;
    for (int o : *offsets) mean += o / static_cast<double>(offsets->size());
    for (size_t k = 0; k < offsets->size(); ++k)
      EXPECT_NEAR((*offsets)[k], mean, kHandpickedPhaseTolerance)
          << kHandpickedClips[k].actor << " " << kHandpickedClips[k].take << " ("
          << (offsets == &arriveOffset ? kHandpickedArrives : kHandpickedLeaves) << ")";
  }
}

TEST(KeyEventsHandPicked, SpreadOverTheClipsIsTheHandPickedSpread) {
  MM_REQUIRE_DATA();
  const HandpickedDetected d = handpickedDetect();
  ASSERT_EQ(d.events.size(), std::size(kHandpickedClips));
  const std::vector<EventSpread> spread = eventSpread(d.events, d.frames, d.frames[0]);
  for (const auto& [name, frame] : {std::pair{kHandpickedArrives, &HandpickedClip::arrives},
                                    std::pair{kHandpickedLeaves, &HandpickedClip::leaves}}) {
    const EventSpread* s = nullptr;
    for (const EventSpread& e : spread)
      if (e.name == name) s = &e;
    ASSERT_NE(s, nullptr) << "no spread of '" << name << "'";
    EXPECT_EQ(s->cells, static_cast<int>(std::size(kHandpickedClips)));
    const double expected = handpickedSpread(frame);
    std::printf("%s: spread %.4f of the timeline (hand-picked %.4f)\n", name, s->fraction, expected);
    EXPECT_NEAR(s->fraction, expected, kHandpickedSpreadTolerance) << name;
  }
}

}  // namespace
}  // namespace mm
