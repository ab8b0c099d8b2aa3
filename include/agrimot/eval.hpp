#pragma once
/// \file
/// Evaluation (Eigen only): fruit counting (MAPE, MPE), detection precision and recall, the
/// multi-object tracking metrics (HOTA, CLEAR-MOT, identity), per height step and cumulative.

#include "agrimot/eval/camera_counts.hpp"
#include "agrimot/eval/clear_mot.hpp"
#include "agrimot/eval/counting.hpp"
#include "agrimot/eval/detection_counts.hpp"
#include "agrimot/eval/height_steps.hpp"
#include "agrimot/eval/hota.hpp"
#include "agrimot/eval/identity.hpp"
#include "agrimot/eval/mot_metrics.hpp"
#include "agrimot/eval/mot_sequence.hpp"
