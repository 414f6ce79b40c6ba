// Detector parameters: one plain struct per stage. Defaults are the `default` preset; the
// table in param_table.h declares every field once (key, range, unit, help, thesis value).
#pragma once

#include <memory>
#include <string>

namespace lintel {

// Lengths marked "px240" are working-image pixels at the thesis's 240-row working image;
// with geometry.scale_with_image they are scaled by rows / 240 so the detector behaves the
// same at other resolutions. Without it (the thesis) they are used as raw pixels.
inline constexpr double kReferenceRows = 240.0;

enum class VerticalEdgeOp { kLaplacian = 0, kSobelX = 1 };
enum class HorizontalEdgeOp { kSobelYY = 0, kSobelY = 1 };
enum class Extractor { kHough = 0, kChain = 1 };
enum class MergeMethod { kThesis = 0, kCollinear = 1 };
enum class MatchMethod { kThesis = 0, kCoverage = 1 };

struct GeometryParams {
  bool scale_with_image = true;  // scale px240 lengths by working rows / 240
  double gain_to_mean =
      90;               // a darker working image is brightened to this mean, grey levels (0 off)
  double max_gain = 3;  // ...by at most this factor
};

struct VerticalParams {
  VerticalEdgeOp edge_op = VerticalEdgeOp::kSobelX;  // Laplacian (thesis) or |d/dx|
  int edge_threshold = 12;  // edge strength below this is zeroed, 8-bit units [0, 255]
  Extractor extractor = Extractor::kChain;  // HoughLinesP (thesis) or chain tracer
  int hough_min_votes = 40;                 // HoughLinesP accumulator threshold, votes (hough only)
  double min_length = 36;                   // shortest segment kept, px240
  double max_gap = 4;                       // largest gap bridged inside a segment, px240
  double max_x_drift = 4;   // hough: |x_top - x_bottom| allowed, px240 (VERT_ENOUGH)
  double max_tilt_deg = 6;  // chain: largest tilt from vertical, degrees (camera pitch/roll)
};

struct VerticalMergeParams {
  MergeMethod method = MergeMethod::kCollinear;
  double hgap = 2;                 // columns apart still the same line, px240
  double vgap = 7;                 // rows of gap still joined, px240
  double max_top_row = 110;        // jambs whose top is below this row are dropped, px240
  bool thesis_lowest_top = false;  // reproduce the thesis's lowestTop bug (wrong variable)
};

struct HorizontalParams {
  HorizontalEdgeOp edge_op = HorizontalEdgeOp::kSobelY;  // d2/dy2 (thesis) or |d/dy|
  int edge_threshold = 12;                               // 8-bit units [0, 255]
  Extractor extractor = Extractor::kChain;
  int hough_min_votes = 10;  // HoughLinesP accumulator threshold, votes (hough only)
  double min_length = 12;    // px240
  double max_gap = 3;        // px240
  double max_slope = 2.0;    // |dy/dx| allowed; perspective lintels slope steeply
  double roi_margin = 13;    // rows searched below the lowest jamb top, px240
};

struct HorizontalMergeParams {
  MergeMethod method = MergeMethod::kCollinear;
  double hgap = 5;  // px240
  double vgap = 3;  // distance from the other's line still collinear, px240
};

struct MatchParams {
  MatchMethod method = MatchMethod::kCoverage;
  double corner_distance = 13;       // lintel end to jamb top, px240
  double min_jamb_separation = 12;   // px240
  double min_lintel_coverage = 0.8;  // fraction of the span between jamb tops with lintel edge
  double min_aspect = 1.5;           // door height / width in the image
  double max_aspect = 8.0;
  double min_jamb_ratio = 0.45;  // shorter jamb / longer jamb
  double nms_iou = 0.1;          // candidates overlapping a better one this much are dropped
  double min_height = 100;       // shortest candidate (lintel to lower jamb end), px240
  bool border_jambs = true;      // a lintel reaching the image border may use it as a jamb
};

// Doorway leaves between jamb pairs (core/detect/leaf_match.h): the real corridor's cue. Off in the
// thesis preset (the thesis has no such stage).
struct LeafParams {
  bool enabled = true;
  double min_contrast = 0.4;  // (wall - leaf) / wall: how much darker the leaf is
  double min_height = 60;     // px240, the shorter jamb
  double min_width = 4;       // px240, between the jambs
  double max_width = 130;     // px240
  double min_aspect =
      4.5;  // height / width (head-on doors show their lintel; leaves are seen edge-on)
  double max_aspect = 14;       // a side door seen at a grazing angle is tall and narrow
  double min_overlap = 0.6;     // rows both jambs cover / the shorter jamb's rows
  double min_jamb_ratio = 0.4;  // shorter / longer jamb
  bool spans_horizon = true;    // both jambs cross the middle row (a level camera's horizon)
  double horizon_margin = 0;    // px240 beyond it, each way
  // The horizon is the corridor's vanishing point's row when one is found (a camera pitched
  // up or down, or mounted low, does not see it in the middle row), else the middle row.
  bool horizon_from_vp = false;
  // Lintel-matched candidates whose inside differs from the wall beside them by less than
  // filter_contrast, either way, are dropped (the corridor's far end); < -1 keeps them all.
  double filter_contrast = 0.15;
};

// The candidate score: a weighted mean of its evidence (ScoreParts), so detections can be
// ranked and one threshold trades recall for precision. Weights are relative.
struct DoorModel;  // core/detect/door_model.h

struct ScoreParams {
  double min = 0;  // candidates scoring below this are dropped, [0, 1]
  // A trained scorer (a config's "model" file): when set, the candidates are every plausible
  // jamb pair, scored by it (its own threshold drops the unlikely ones before score.min does);
  // the hand-weighted parts below then only describe each candidate. Not a slider.
  std::shared_ptr<const DoorModel> model;
  double w_jamb_length = 1;
  double w_straightness = 1;
  double w_coverage = 1;
  double w_corners = 1;
  double w_edges = 1;
  double w_aspect = 1;
  double aspect_ideal = 2.4;   // height / width of a door seen square on (2.03 m x 0.85 m)
  double edge_full = 40;       // 8-bit gradient (Sobel / 4) that counts as a full-strength edge
  double border_factor = 0.8;  // a border jamb is weaker evidence than a seen one
};

// Laser stripe extraction (issue 5; the thesis never built it, so thesis = default).
struct StripeParams {
  double min_peak = 14;      // 8-bit: weakest stripe accepted (background-free redness)
  double saturation = 250;   // 8-bit: a red value this high at the peak is clipped
  double ambiguity = 0.5;    // a second peak this strong (vs the first) means a reflection
  double continuity_px = 3;  // a row may differ this much from a neighbouring column's
  double single_frame_confidence = 0.5;  // confidence factor without a laser-off frame
};

// Doorway verification in the laser plane (metres, degrees).
struct VerifyParams {
  double wall_min_length = 0.25;  // wall seen on each side of the opening, at least
  double max_angle_deg = 8;       // the two wall lines are this close to parallel
  double max_offset = 0.05;       // and the right one lies this close to the left one's line
  double min_width = 0.70;        // opening width accepted
  double max_width = 1.20;
  double min_setback = 0.05;      // a leaf or the room behind lies at least this far behind
  double min_proud = 0.05;        // a surface this far in front of the wall is furniture
  double min_coverage = 0.3;      // share of the opening's columns that must have a return
  double split_tolerance = 0.03;  // split-and-merge: points this far off a line split it
  double max_range = 6.0;         // verify only candidates this close
};

// The closed loop (Search, Verify, Notify) on the chair.
struct LoopParams {
  int persist_frames = 3;          // a candidate tracked this many frames is worth verifying
  int reserve_persist_frames = 6;  // ...this many once reserve_from of the duty limit is spent
  double reserve_from = 0.35;      // share of laser_duty_max
  double track_iou = 0.3;          // a detection overlapping a track this much continues it
  int track_max_missed = 4;        // frames a track survives without a detection
  double smoothing = 0.5;          // of a track's box: 0 follows each detection, 0.9 is heavy
  double settle_ms = 10;           // between the laser's reported switch and an exposure's start
  double verify_timeout_ms = 250;  // from laser on to a verdict: the longest a pair holds it on
  double laser_duty_max = 0.2;     // laser on-time share over duty_window_s
  double duty_window_s = 10;
  double reverify_s = 1.5;    // a track is verified again after this (distance updates)
  double retry_nearer = 0.2;  // a weak failure is tried again this share of its distance nearer
  double camera_timeout_ms = 1000;     // watchdog: a camera silent this long is stalled
  double controller_timeout_ms = 500;  // and a controller whose reports stop
  double near_m = 1.5;                 // distance classes: near < near_m <= mid < far_m <= far
  double far_m = 3.0;
  double announce_max_m = 5.0;    // verified doorways farther than this are not announced
  double chair_speed = 0.8;       // m/s, to follow a doorway between verifications
  bool align_pair = true;         // warp the laser-off frame onto the laser-on one
  bool centre_pan = true;         // turn the camera to a candidate near the edge of the view
  double centre_beyond_deg = 20;  // ...whose outer jamb is farther than this from the axis
  double centre_retry_deg = 8;    // ...or, once it failed, whose centre is farther than this
  double pan_limit_deg = 60;      // centring turns at most this far from straight ahead
  double pan_settle_ms = 60;      // a frame counts once the pan is reported steady this long
  double aim_timeout_ms = 1500;   // from the pan command to a steady view
};

// How the chair tells its user: the glove's patterns, spoken phrases (espeak-ng), or both.
enum class SpeechLanguage { kEnglish, kGerman };
enum class SpeechVoice { kDefault, kFemale, kMale, kWhisper };
struct NotifyParams {
  bool glove = true;    // doorway patterns on the tactile glove
  bool speech = false;  // doorway and safety phrases spoken (espeak-ng)
  SpeechLanguage language = SpeechLanguage::kEnglish;
  SpeechVoice voice = SpeechVoice::kDefault;
  int rate_wpm = 175;         // words per minute (espeak-ng: 80..450)
  int volume = 100;           // espeak-ng amplitude, 100 normal
  int pitch = 50;             // espeak-ng base pitch, 50 normal
  double max_age_s = 3;       // a doorway phrase not begun this long after the news is dropped
  bool speak_repeats = true;  // say a doorway again when its direction or distance class changes
};

struct DetectorParams {
  GeometryParams geometry;
  VerticalParams vertical;
  VerticalMergeParams vmerge;
  HorizontalParams horizontal;
  HorizontalMergeParams hmerge;
  MatchParams match;
  LeafParams leaf;
  ScoreParams score;
  StripeParams stripe;
  VerifyParams verify;
  LoopParams loop;
  NotifyParams notify;
};

// Working-image pixels for a px240 length at `rows` working rows.
inline double ScaledPx(const GeometryParams& g, double px240, int rows) {
  return g.scale_with_image ? px240 * rows / kReferenceRows : px240;
}

}  // namespace lintel
