#pragma once
/// \file
/// Perception (Eigen only): the paper's Algorithm 1, which lifts 2D detections (box, mask, score)
/// with an organized point cloud and the camera pose to 3D detections for the tracker, with its
/// pieces (masks, COCO RLE, point clouds, sphere fits, the sensor model, ROI boxes) and the
/// dataset value types a recording is read into. Includes <agrimot/agrimot.hpp>.

#include "agrimot/agrimot.hpp"

#include "agrimot/perception/coco_rle.hpp"
#include "agrimot/perception/detection2d.hpp"
#include "agrimot/perception/lift.hpp"
#include "agrimot/perception/mask.hpp"
#include "agrimot/perception/point_cloud.hpp"
#include "agrimot/perception/roi.hpp"
#include "agrimot/perception/sensor_model.hpp"
#include "agrimot/perception/sphere_fit.hpp"

#include "agrimot/dataset/frame_record.hpp"
#include "agrimot/dataset/pinhole_camera.hpp"
#include "agrimot/dataset/sequence.hpp"
#include "agrimot/dataset/sequence_source.hpp"
