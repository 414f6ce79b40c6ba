// The parameter table: every tunable value of the detector, declared once.
#include "core/params/param_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/util/edit_distance.h"

namespace lintel {
namespace {

// Each entry binds a key to one struct field through two capture-free lambdas.
#define LINTEL_PARAM(KEY, TYPE, FIELD, DEF, THESIS, LO, HI, STEP, UNIT, HELP, ...)                \
  ParamSpec {                                                                                     \
    KEY, ParamType::TYPE, DEF, THESIS, LO, HI, STEP, UNIT, HELP, {__VA_ARGS__},                   \
        [](const DetectorParams& p) { return static_cast<double>(p.FIELD); },                     \
        [](DetectorParams& p, double v) {                                                         \
          p.FIELD = static_cast<decltype(p.FIELD)>(                                               \
              static_cast<                                                                        \
                  std::conditional_t<std::is_enum_v<decltype(p.FIELD)>, int, decltype(p.FIELD)>>( \
                  std::is_floating_point_v<decltype(p.FIELD)> ? v : std::round(v)));              \
        }                                                                                         \
  }

const std::vector<ParamSpec>& Table() {
  static const std::vector<ParamSpec> table = {
      LINTEL_PARAM("geometry.scale_with_image", kBool, geometry.scale_with_image, 1, 0, 0, 1, 1, "",
                   "Scale px240 lengths by working rows / 240 (thesis: raw pixels)"),
      LINTEL_PARAM("geometry.gain_to_mean", kDouble, geometry.gain_to_mean, 90, 0, 0, 255, 5,
                   "8-bit",
                   "A working image darker than this mean grey level is brightened to it (0: "
                   "never), so dim frames keep their edges"),
      LINTEL_PARAM("geometry.max_gain", kDouble, geometry.max_gain, 3, 1, 1, 8, 0.1, "x",
                   "Largest brightening gain (noise is gained too)"),

      LINTEL_PARAM("vertical.edge_op", kEnum, vertical.edge_op, 1, 0, 0, 1, 1, "",
                   "Vertical-edge operator: 3x3 Laplacian (thesis) or absolute d/dx Sobel with "
                   "horizontal non-maximum suppression",
                   "laplacian", "sobel_x"),
      LINTEL_PARAM("vertical.edge_threshold", kInt, vertical.edge_threshold, 12, 32, 0, 255, 1,
                   "8-bit", "Vertical-edge strength below this is set to zero"),
      LINTEL_PARAM("vertical.extractor", kEnum, vertical.extractor, 1, 0, 0, 1, 1, "",
                   "Segment finder: probabilistic Hough over all angles (thesis) or a chain "
                   "tracer restricted to near-vertical lines",
                   "hough", "chain"),
      LINTEL_PARAM("vertical.hough_min_votes", kInt, vertical.hough_min_votes, 40, 40, 1, 200, 1,
                   "votes", "HoughLinesP accumulator threshold (hough extractor only)"),
      LINTEL_PARAM("vertical.min_length", kDouble, vertical.min_length, 36, 40, 5, 240, 1, "px240",
                   "Shortest vertical segment kept"),
      LINTEL_PARAM("vertical.max_gap", kDouble, vertical.max_gap, 4, 4, 0, 30, 1, "px240",
                   "Largest gap bridged inside one vertical segment"),
      LINTEL_PARAM("vertical.max_x_drift", kDouble, vertical.max_x_drift, 4, 4, 0, 30, 1, "px240",
                   "Hough extractor: largest |x_top - x_bottom| (VERT_ENOUGH)"),
      LINTEL_PARAM("vertical.max_tilt_deg", kDouble, vertical.max_tilt_deg, 6, 6, 0, 30, 0.5, "deg",
                   "Chain extractor: largest tilt of a jamb from vertical"),

      LINTEL_PARAM("vmerge.method", kEnum, vmerge.method, 1, 0, 0, 1, 1, "",
                   "Vertical merge: the thesis's neighbour rules or collinear union", "thesis",
                   "collinear"),
      LINTEL_PARAM("vmerge.hgap", kDouble, vmerge.hgap, 2, 2, 0, 20, 1, "px240",
                   "Columns apart that still count as the same vertical line (HGAP)"),
      LINTEL_PARAM("vmerge.vgap", kDouble, vmerge.vgap, 7, 7, 0, 60, 1, "px240",
                   "Rows of gap still joined into one vertical line (VGAP)"),
      LINTEL_PARAM("vmerge.max_top_row", kDouble, vmerge.max_top_row, 110, 85, 0, 240, 1, "px240",
                   "Jambs whose top lies below this row are dropped (MIN_VLINE_TOP)"),
      LINTEL_PARAM("vmerge.thesis_lowest_top", kBool, vmerge.thesis_lowest_top, 0, 1, 0, 1, 1, "",
                   "Reproduce the thesis defect: lowestTop read from a stale line"),

      LINTEL_PARAM(
          "horizontal.edge_op", kEnum, horizontal.edge_op, 1, 0, 0, 1, 1, "",
          "Horizontal-edge operator: 2nd-order y Sobel (thesis) or absolute d/dy Sobel with "
          "vertical non-maximum suppression",
          "sobel_yy", "sobel_y"),
      LINTEL_PARAM("horizontal.edge_threshold", kInt, horizontal.edge_threshold, 12, 32, 0, 255, 1,
                   "8-bit", "Horizontal-edge strength below this is set to zero"),
      LINTEL_PARAM("horizontal.extractor", kEnum, horizontal.extractor, 1, 0, 0, 1, 1, "",
                   "Segment finder: probabilistic Hough (thesis) or a chain tracer over "
                   "slopes up to horizontal.max_slope",
                   "hough", "chain"),
      LINTEL_PARAM("horizontal.hough_min_votes", kInt, horizontal.hough_min_votes, 10, 10, 1, 200,
                   1, "votes", "HoughLinesP accumulator threshold (hough extractor only)"),
      LINTEL_PARAM("horizontal.min_length", kDouble, horizontal.min_length, 12, 15, 2, 240, 1,
                   "px240", "Shortest horizontal segment kept"),
      LINTEL_PARAM("horizontal.max_gap", kDouble, horizontal.max_gap, 3, 5, 0, 30, 1, "px240",
                   "Largest gap bridged inside one horizontal segment"),
      LINTEL_PARAM("horizontal.max_slope", kDouble, horizontal.max_slope, 2.0, 0.75, 0, 10, 0.05,
                   "dy/dx", "Steepest lintel kept (HORZ_ENOUGH); side doors slope steeply"),
      LINTEL_PARAM("horizontal.roi_margin", kDouble, horizontal.roi_margin, 13, 0, 0, 120, 1,
                   "px240", "Rows below the lowest jamb top that are still searched for lintels"),

      LINTEL_PARAM("hmerge.method", kEnum, hmerge.method, 1, 0, 0, 1, 1, "",
                   "Horizontal merge: the thesis's rules (improper joins, Fig. 4.12) or "
                   "collinear union",
                   "thesis", "collinear"),
      LINTEL_PARAM("hmerge.hgap", kDouble, hmerge.hgap, 5, 5, 0, 40, 1, "px240",
                   "Horizontal gap still joined (HGAP)"),
      LINTEL_PARAM("hmerge.vgap", kDouble, hmerge.vgap, 3, 4, 0, 30, 1, "px240",
                   "Vertical offset still the same line (VGAP)"),

      LINTEL_PARAM("match.method", kEnum, match.method, 1, 0, 0, 1, 1, "",
                   "Jamb-lintel matching: thesis (first match per lintel) or lintel coverage "
                   "over every jamb pair with non-maximum suppression",
                   "thesis", "coverage"),
      LINTEL_PARAM("match.corner_distance", kDouble, match.corner_distance, 13, 13, 1, 60, 1,
                   "px240", "Largest distance from a lintel end to a jamb top (CORNER_DISTANCE)"),
      LINTEL_PARAM("match.min_jamb_separation", kDouble, match.min_jamb_separation, 12, 12, 1, 240,
                   1, "px240", "Jamb tops must be further apart than this (JAMB_DISTANCE)"),
      LINTEL_PARAM("match.min_lintel_coverage", kDouble, match.min_lintel_coverage, 0.8, 0, 0, 1,
                   0.05, "fraction", "Part of the span between jamb tops covered by lintel edges"),
      LINTEL_PARAM("match.min_aspect", kDouble, match.min_aspect, 1.5, 0, 0, 20, 0.1, "h/w",
                   "Smallest candidate height / width"),
      LINTEL_PARAM("match.max_aspect", kDouble, match.max_aspect, 8, 1000, 0, 1000, 0.5, "h/w",
                   "Largest candidate height / width"),
      LINTEL_PARAM("match.min_jamb_ratio", kDouble, match.min_jamb_ratio, 0.45, 0, 0, 1, 0.05,
                   "fraction", "Shorter jamb length / longer jamb length"),
      LINTEL_PARAM("match.nms_iou", kDouble, match.nms_iou, 0.1, 1, 0, 1, 0.05, "IoU",
                   "A candidate overlapping a better one by more than this is dropped (1: off)"),
      LINTEL_PARAM(
          "match.min_height", kDouble, match.min_height, 100, 0, 0, 240, 1, "px240",
          "Shortest candidate, lintel to the lower jamb end (doors within range are tall)"),
      LINTEL_PARAM("match.border_jambs", kBool, match.border_jambs, 1, 0, 0, 1, 1, "",
                   "A lintel reaching the image border may use the border as its second jamb "
                   "(near doors cut by the frame; coverage matching only)"),
      LINTEL_PARAM(
          "leaf.enabled", kBool, leaf.enabled, 1, 0, 0, 1, 1, "",
          "Also take a pair of jambs as a doorway when the leaf between them is darker than "
          "the wall on both sides (no lintel needed: side doors, lintels cut by the frame)"),
      LINTEL_PARAM("leaf.min_contrast", kDouble, leaf.min_contrast, 0.4, 0.4, 0, 1, 0.01,
                   "fraction",
                   "How much darker the leaf must be than the brighter wall beside it: (wall - "
                   "leaf) / wall"),
      LINTEL_PARAM("leaf.min_height", kDouble, leaf.min_height, 60, 60, 0, 240, 1, "px240",
                   "Shortest jamb of a leaf (px240: pixels at 240 working rows)"),
      LINTEL_PARAM("leaf.min_width", kDouble, leaf.min_width, 4, 4, 1, 320, 1, "px240",
                   "Narrowest leaf, jamb to jamb"),
      LINTEL_PARAM("leaf.max_width", kDouble, leaf.max_width, 130, 130, 1, 320, 1, "px240",
                   "Widest leaf, jamb to jamb"),
      LINTEL_PARAM(
          "leaf.min_aspect", kDouble, leaf.min_aspect, 4.5, 4.5, 0, 30, 0.1, "h/w",
          "Smallest leaf height / width (a door seen head-on, 2.4, shows its lintel and is "
          "matched by it; leaves are the doors seen at a grazing angle, 5 to 10)"),
      LINTEL_PARAM("leaf.max_aspect", kDouble, leaf.max_aspect, 14, 14, 1, 100, 0.5, "h/w",
                   "Largest leaf height / width (a side door at a grazing angle is narrow)"),
      LINTEL_PARAM("leaf.min_overlap", kDouble, leaf.min_overlap, 0.6, 0.6, 0, 1, 0.05, "fraction",
                   "Rows both jambs cover / rows of the shorter jamb"),
      LINTEL_PARAM("leaf.min_jamb_ratio", kDouble, leaf.min_jamb_ratio, 0.4, 0.4, 0, 1, 0.05,
                   "fraction",
                   "Shorter jamb / longer jamb (perspective makes the near jamb the longer)"),
      LINTEL_PARAM(
          "leaf.spans_horizon", kBool, leaf.spans_horizon, 1, 1, 0, 1, 1, "",
          "Both jambs of a leaf cross the middle row: a doorway stands on the floor and is taller "
          "than the camera, so it spans a level camera's horizon (a picture frame does not)"),
      LINTEL_PARAM(
          "leaf.horizon_margin", kDouble, leaf.horizon_margin, 0, 0, -120, 120, 1, "px240",
          "How far beyond the middle row each way the jambs must reach (negative: tolerance "
          "for a camera tilted down or up)"),
      LINTEL_PARAM(
          "leaf.horizon_from_vp", kBool, leaf.horizon_from_vp, 0, 0, 0, 1, 1, "",
          "The horizon a leaf must span is the row of the corridor's vanishing point when one "
          "is found (10-90% of the height), not the middle row: a camera pitched up or down, "
          "or mounted low, sees its horizon elsewhere"),
      LINTEL_PARAM("leaf.filter_contrast", kDouble, leaf.filter_contrast, 0.15, -2, -2, 1, 0.01,
                   "fraction",
                   "A lintel-matched candidate whose inside is neither darker nor lighter than the "
                   "wall beside "
                   "it by this ((wall - inside) / wall, either sign) is dropped: the corridor's "
                   "bright far end "
                   "between two walls (< 0: keep all; applies with leaf.enabled)"),
      LINTEL_PARAM("score.min", kDouble, score.min, 0, 0, 0, 1, 0.01, "score",
                   "Candidates scoring below this are dropped: the one threshold that trades "
                   "recall for precision"),
      LINTEL_PARAM("score.w_jamb_length", kDouble, score.w_jamb_length, 1, 1, 0, 1, 0.05, "weight",
                   "Score weight: share of the door's height covered by its jambs"),
      LINTEL_PARAM("score.w_straightness", kDouble, score.w_straightness, 1, 1, 0, 1, 0.05,
                   "weight",
                   "Score weight: share of jamb rows with the edge within 1 px of the line"),
      LINTEL_PARAM("score.w_coverage", kDouble, score.w_coverage, 1, 1, 0, 1, 0.05, "weight",
                   "Score weight: share of lintel columns with a horizontal edge on the line"),
      LINTEL_PARAM("score.w_corners", kDouble, score.w_corners, 1, 1, 0, 1, 0.05, "weight",
                   "Score weight: lintel edge reaching both jamb tops"),
      LINTEL_PARAM("score.w_edges", kDouble, score.w_edges, 1, 1, 0, 1, 0.05, "weight",
                   "Score weight: edge strength along jambs and lintel"),
      LINTEL_PARAM("score.w_aspect", kDouble, score.w_aspect, 1, 1, 0, 1, 0.05, "weight",
                   "Score weight: height / width close to a door's"),
      LINTEL_PARAM("score.aspect_ideal", kDouble, score.aspect_ideal, 2.4, 2.4, 1, 6, 0.1, "h/w",
                   "Height / width of a door seen square on (2.03 m x 0.85 m is 2.4)"),
      LINTEL_PARAM("score.edge_full", kDouble, score.edge_full, 40, 40, 1, 255, 1, "8-bit",
                   "Edge strength (Sobel / 4) that counts as a full-strength edge"),
      LINTEL_PARAM("score.border_factor", kDouble, score.border_factor, 0.8, 0.8, 0, 1, 0.05,
                   "factor", "Score multiplier when one jamb is the image border"),
      LINTEL_PARAM("stripe.min_peak", kDouble, stripe.min_peak, 14, 14, 1, 255, 1, "8-bit",
                   "Weakest laser stripe accepted, as background-free redness R - max(G, B)"),
      LINTEL_PARAM("stripe.saturation", kDouble, stripe.saturation, 250, 250, 100, 255, 1, "8-bit",
                   "A red value this high at the peak is clipped: its centre is unknown"),
      LINTEL_PARAM("stripe.ambiguity", kDouble, stripe.ambiguity, 0.5, 0.5, 0.05, 1, 0.05, "ratio",
                   "A second peak this strong relative to the first is a reflection"),
      LINTEL_PARAM("stripe.continuity_px", kDouble, stripe.continuity_px, 3, 3, 0.5, 20, 0.5, "px",
                   "Rows of neighbouring columns closer than this count as one stripe"),
      LINTEL_PARAM("stripe.single_frame_confidence", kDouble, stripe.single_frame_confidence, 0.5,
                   0.5, 0.05, 1, 0.05, "factor",
                   "Confidence factor when no laser-off frame is available"),
      LINTEL_PARAM("verify.wall_min_length", kDouble, verify.wall_min_length, 0.25, 0.25, 0.05, 2,
                   0.05, "m", "Wall seen on each side of the opening, at least"),
      LINTEL_PARAM("verify.max_angle_deg", kDouble, verify.max_angle_deg, 8, 8, 0.5, 45, 0.5, "deg",
                   "The wall lines left and right of the opening are this close to parallel"),
      LINTEL_PARAM("verify.max_offset", kDouble, verify.max_offset, 0.05, 0.05, 0.005, 0.5, 0.005,
                   "m", "The right wall lies this close to the left wall's line"),
      LINTEL_PARAM("verify.min_width", kDouble, verify.min_width, 0.70, 0.70, 0.3, 3, 0.01, "m",
                   "Narrowest opening accepted (ADA clear width is 0.815 m)"),
      LINTEL_PARAM("verify.max_width", kDouble, verify.max_width, 1.20, 1.20, 0.3, 4, 0.01, "m",
                   "Widest opening accepted"),
      LINTEL_PARAM("verify.min_setback", kDouble, verify.min_setback, 0.05, 0.05, 0.01, 1, 0.01,
                   "m", "A closed leaf or the room behind lies at least this far behind the wall"),
      LINTEL_PARAM("verify.min_proud", kDouble, verify.min_proud, 0.05, 0.05, 0.01, 1, 0.01, "m",
                   "A surface this far in front of the wall line is furniture, not an opening"),
      LINTEL_PARAM("verify.min_coverage", kDouble, verify.min_coverage, 0.3, 0.3, 0, 1, 0.05,
                   "fraction", "Share of the opening's columns that must have a laser return"),
      LINTEL_PARAM("verify.split_tolerance", kDouble, verify.split_tolerance, 0.03, 0.03, 0.005,
                   0.3, 0.005, "m", "Split-and-merge: a point this far off a line splits it"),
      LINTEL_PARAM("verify.max_range", kDouble, verify.max_range, 6, 6, 0.5, 12, 0.5, "m",
                   "Candidates farther than this are not verified"),
      LINTEL_PARAM("loop.persist_frames", kInt, loop.persist_frames, 3, 3, 1, 30, 1, "frames",
                   "A candidate tracked in this many frames is worth a laser verification"),
      LINTEL_PARAM("loop.reserve_persist_frames", kInt, loop.reserve_persist_frames, 6, 6, 1, 60, 1,
                   "frames",
                   "Once loop.reserve_from of the laser's duty limit is spent, only candidates "
                   "tracked this many frames are verified (the rest is kept for doorways the "
                   "chair approaches)"),
      LINTEL_PARAM("loop.reserve_from", kDouble, loop.reserve_from, 0.35, 0.35, 0, 1, 0.05,
                   "fraction",
                   "Share of loop.laser_duty_max spent from which only long-tracked candidates "
                   "(loop.reserve_persist_frames) get the laser"),
      LINTEL_PARAM("loop.track_iou", kDouble, loop.track_iou, 0.3, 0.3, 0.05, 0.95, 0.05, "IoU",
                   "A detection overlapping a track this much continues it"),
      LINTEL_PARAM("loop.track_max_missed", kInt, loop.track_max_missed, 4, 4, 0, 30, 1, "frames",
                   "Frames a track survives without a detection"),
      LINTEL_PARAM("loop.smoothing", kDouble, loop.smoothing, 0.5, 0.5, 0, 0.95, 0.05, "",
                   "Smoothing of a track's box (0 follows each detection)"),
      LINTEL_PARAM("loop.settle_ms", kDouble, loop.settle_ms, 10, 10, 0, 500, 5, "ms",
                   "Margin between the laser reported on (or off) and the start of an exposure "
                   "that counts as laser-on (clean)"),
      LINTEL_PARAM("loop.verify_timeout_ms", kDouble, loop.verify_timeout_ms, 250, 600, 100, 5000,
                   50, "ms",
                   "The laser is on at most this long for one pair: without its laser-on frame "
                   "by then, the verification is abandoned and the laser switched off (a pair "
                   "takes about 80 ms at 15 frames/s)"),
      LINTEL_PARAM("loop.laser_duty_max", kDouble, loop.laser_duty_max, 0.2, 0.2, 0.01, 1, 0.01,
                   "fraction",
                   "Largest share of time the laser may be on, over loop.duty_window_s"),
      LINTEL_PARAM("loop.duty_window_s", kDouble, loop.duty_window_s, 10, 10, 1, 120, 1, "s",
                   "Window over which the laser's duty cycle is limited"),
      LINTEL_PARAM(
          "loop.reverify_s", kDouble, loop.reverify_s, 1.5, 1.5, 0.2, 30, 0.1, "s",
          "A tracked candidate is verified again after this (its distance class may change)"),
      LINTEL_PARAM("loop.retry_nearer", kDouble, loop.retry_nearer, 0.2, 0.2, 0, 0.9, 0.05,
                   "fraction",
                   "A failure measured far off (beyond loop.far_m) or with too few laser returns "
                   "is tried again once the chair has come this share of its distance nearer "
                   "(0: after loop.reverify_s)"),
      LINTEL_PARAM("loop.camera_timeout_ms", kDouble, loop.camera_timeout_ms, 1000, 1000, 100,
                   10000, 100, "ms", "Watchdog: a camera silent this long is stalled"),
      LINTEL_PARAM("loop.controller_timeout_ms", kDouble, loop.controller_timeout_ms, 500, 500, 100,
                   10000, 100, "ms",
                   "Watchdog: a controller whose reports stop this long is stalled"),
      LINTEL_PARAM("loop.near_m", kDouble, loop.near_m, 1.5, 1.5, 0.3, 5, 0.1, "m",
                   "Doorways closer than this are 'near' (the glove pulses fastest)"),
      LINTEL_PARAM("loop.far_m", kDouble, loop.far_m, 3, 3, 0.5, 10, 0.1, "m",
                   "Doorways at least this far are 'far'; between near_m and far_m 'mid'"),
      LINTEL_PARAM("loop.announce_max_m", kDouble, loop.announce_max_m, 5, 5, 0.5, 12, 0.1, "m",
                   "Verified doorways farther than this are not announced"),
      LINTEL_PARAM("loop.chair_speed", kDouble, loop.chair_speed, 0.8, 0.8, 0, 3, 0.1, "m/s",
                   "The chair's usual speed, to follow a doorway between verifications"),
      LINTEL_PARAM("loop.align_pair", kBool, loop.align_pair, 1, 0, 0, 1, 1, "",
                   "Warp the laser-off frame onto the laser-on one (the chair moved between them)"),
      LINTEL_PARAM(
          "loop.centre_pan", kBool, loop.centre_pan, 1, 0, 0, 1, 1, "",
          "Turn the pan unit to centre a candidate near the edge of the view before verifying it"),
      LINTEL_PARAM(
          "loop.centre_beyond_deg", kDouble, loop.centre_beyond_deg, 20, 20, 0, 40, 1, "deg",
          "Centre a candidate whose outer jamb lies farther than this from the camera's axis"),
      LINTEL_PARAM("loop.centre_retry_deg", kDouble, loop.centre_retry_deg, 8, 8, 0, 40, 1, "deg",
                   "Verify a candidate that failed before centred if its centre lies farther than "
                   "this from the axis"),
      LINTEL_PARAM("loop.pan_limit_deg", kDouble, loop.pan_limit_deg, 60, 60, 0, 90, 5, "deg",
                   "Centring turns the pan unit at most this far from straight ahead"),
      LINTEL_PARAM("loop.pan_settle_ms", kDouble, loop.pan_settle_ms, 60, 60, 0, 500, 10, "ms",
                   "A frame counts once the pan is reported steady for this long (no motion blur)"),
      LINTEL_PARAM("loop.aim_timeout_ms", kDouble, loop.aim_timeout_ms, 1500, 1500, 200, 10000, 100,
                   "ms",
                   "From the pan command to a steady view; then the verification is abandoned"),
      LINTEL_PARAM("notify.glove", kBool, notify.glove, 1, 1, 0, 1, 1, "",
                   "Tell verified doorways on the tactile glove (a 3x3 pattern)"),
      LINTEL_PARAM("notify.speech", kBool, notify.speech, 0, 0, 0, 1, 1, "",
                   "Say verified doorways and safety messages aloud (espeak-ng; loop --speech)"),
      LINTEL_PARAM("notify.language", kEnum, notify.language, 0, 0, 0, 1, 1, "",
                   "The phrases' language (docs/speech.md): en or de", "en", "de"),
      LINTEL_PARAM("notify.voice", kEnum, notify.voice, 0, 0, 0, 3, 1, "",
                   "espeak-ng voice variant for the language", "default", "female", "male",
                   "whisper"),
      LINTEL_PARAM("notify.rate_wpm", kInt, notify.rate_wpm, 175, 175, 80, 450, 5, "wpm",
                   "Speaking rate, words per minute"),
      LINTEL_PARAM("notify.volume", kInt, notify.volume, 100, 100, 0, 200, 5, "",
                   "Speech amplitude (100 normal)"),
      LINTEL_PARAM("notify.pitch", kInt, notify.pitch, 50, 50, 0, 99, 1, "",
                   "Speech base pitch (50 normal)"),
      LINTEL_PARAM("notify.max_age_s", kDouble, notify.max_age_s, 3, 3, 0.5, 20, 0.5, "s",
                   "A doorway phrase that has not begun this long after its news is dropped, "
                   "never spoken late"),
      LINTEL_PARAM("notify.speak_repeats", kBool, notify.speak_repeats, 1, 1, 0, 1, 1, "",
                   "Speak a doorway again when its direction or distance class changes (the "
                   "glove always plays it)"),
  };
  return table;
}

#undef LINTEL_PARAM

}  // namespace

std::span<const ParamSpec> ParamTable() { return Table(); }

const ParamSpec* FindParam(std::string_view key) {
  for (const ParamSpec& spec : Table()) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

std::string SuggestKey(std::string_view key) {
  std::string best;
  size_t best_distance = key.size() / 2 + 2;  // further than this is not a typo
  for (const ParamSpec& spec : Table()) {
    const size_t d = EditDistance(key, spec.key);
    // A bare field name ("max_gap") also suggests its full key.
    const size_t tail = EditDistance(key, spec.key.substr(spec.key.find('.') + 1));
    const size_t score = std::min(d, tail + 1);
    if (score < best_distance) {
      best_distance = score;
      best = std::string(spec.key);
    }
  }
  return best;
}

std::string ParamSpec::Format(double value) const {
  switch (type) {
    case ParamType::kBool:
      return value != 0 ? "true" : "false";
    case ParamType::kEnum: {
      const auto i = static_cast<size_t>(value);
      return i < enum_names.size() ? std::string(enum_names[i]) : std::to_string(i);
    }
    case ParamType::kInt:
      return std::to_string(static_cast<long long>(std::llround(value)));
    case ParamType::kDouble: {
      std::ostringstream out;
      out << value;
      return out.str();
    }
  }
  return {};
}

std::optional<double> ParamSpec::Parse(std::string_view text, std::string* error) const {
  auto fail = [&](std::string message) -> std::optional<double> {
    if (error) *error = std::move(message);
    return std::nullopt;
  };
  std::optional<double> value;
  switch (type) {
    case ParamType::kBool:
      if (text == "true" || text == "1" || text == "on") value = 1;
      if (text == "false" || text == "0" || text == "off") value = 0;
      if (!value) return fail("expected true or false, got '" + std::string(text) + "'");
      return value;
    case ParamType::kEnum: {
      std::string names;
      for (size_t i = 0; i < enum_names.size(); ++i) {
        if (enum_names[i] == text) return static_cast<double>(i);
        names += (i ? ", " : "") + std::string(enum_names[i]);
      }
      return fail("expected one of " + names + ", got '" + std::string(text) + "'");
    }
    case ParamType::kInt:
    case ParamType::kDouble: {
      double v = 0;
      const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) {
        return fail("expected a number, got '" + std::string(text) + "'");
      }
      if (type == ParamType::kInt && v != std::round(v)) {
        return fail("expected an integer, got '" + std::string(text) + "'");
      }
      value = v;
      break;
    }
  }
  if (*value < min || *value > max) {
    return fail("value " + std::string(text) + " is out of range [" + Format(min) + ", " +
                Format(max) + "]");
  }
  return value;
}

std::optional<Preset> PresetFromString(std::string_view name) {
  if (name == "default") return Preset::kDefault;
  if (name == "thesis") return Preset::kThesis;
  return std::nullopt;
}

DetectorParams MakePreset(Preset preset) {
  DetectorParams params;
  for (const ParamSpec& spec : Table()) {
    spec.set(params, preset == Preset::kThesis ? spec.thesis_value : spec.default_value);
  }
  return params;
}

std::vector<std::string> Validate(const DetectorParams& params) {
  std::vector<std::string> problems;
  for (const ParamSpec& spec : Table()) {
    const double v = spec.get(params);
    if (!std::isfinite(v) || v < spec.min || v > spec.max) {
      problems.push_back(std::string(spec.key) + ": value " + spec.Format(v) +
                         " is out of range [" + spec.Format(spec.min) + ", " +
                         spec.Format(spec.max) + "]");
    }
  }
  if (params.verify.min_width > params.verify.max_width) {
    problems.push_back("verify.min_width: must not exceed verify.max_width");
  }
  if (params.loop.near_m >= params.loop.far_m) {
    problems.push_back("loop.near_m: must be less than loop.far_m");
  }
  if (params.match.min_aspect > params.match.max_aspect) {
    problems.push_back("match.min_aspect: must not exceed match.max_aspect");
  }
  if (params.leaf.min_aspect > params.leaf.max_aspect) {
    problems.push_back("leaf.min_aspect: must not exceed leaf.max_aspect");
  }
  if (params.leaf.min_width > params.leaf.max_width) {
    problems.push_back("leaf.min_width: must not exceed leaf.max_width");
  }
  return problems;
}

std::vector<double> ParamValues(const DetectorParams& params) {
  std::vector<double> v;
  for (const ParamSpec& spec : ParamTable()) v.push_back(spec.get(params));
  return v;
}

std::vector<std::string> ChangedKeys(const DetectorParams& params) {
  std::vector<std::string> keys;
  for (const ParamSpec& spec : Table()) {
    if (spec.get(params) != spec.default_value) keys.emplace_back(spec.key);
  }
  return keys;
}

std::string ParamTableMarkdown() {
  std::ostringstream out;
  out << "| key | default | thesis | range | step | unit | meaning |\n";
  out << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const ParamSpec& spec : Table()) {
    std::string range;
    if (spec.type == ParamType::kEnum) {
      for (size_t i = 0; i < spec.enum_names.size(); ++i) {
        range += (i ? " \\| " : "") + std::string(spec.enum_names[i]);
      }
    } else if (spec.type == ParamType::kBool) {
      range = "true \\| false";
    } else {
      range = spec.Format(spec.min) + " to " + spec.Format(spec.max);
    }
    out << "| `" << spec.key << "` | " << spec.Format(spec.default_value) << " | "
        << spec.Format(spec.thesis_value) << " | " << range << " | "
        << (spec.type == ParamType::kEnum || spec.type == ParamType::kBool ? std::string("")
                                                                           : spec.Format(spec.step))
        << " | " << spec.unit << " | " << spec.help << " |\n";
  }
  return out.str();
}

std::string ParamDocs() {
  return "# Detector parameters\n\n"
         "Generated by `lintel --param-docs` from the parameter table "
         "(core/params/param_table.cpp);\n"
         "a test fails when this file and the table disagree.\n\n"
         "Set a value in a config file (`{\"lintel_config_version\": 1, \"params\": "
         "{\"vertical\":\n"
         "{\"edge_threshold\": 20}}}`) or on the command line (`--set "
         "vertical.edge_threshold=20`).\n"
         "Order: the preset (`--preset`, or the file's `preset` key), then the file, then each "
         "`--set`.\n"
         "Lengths in px240 are working-image pixels at a 240-row working image (half of a 480-row\n"
         "frame), scaled with the image when `geometry.scale_with_image` is true.\n\n" +
         ParamTableMarkdown();
}

}  // namespace lintel
