// Temporal anti-aliasing (issue 16): motion vectors (src/passes/motion_vectors) and the TAA resolve
// (src/passes/taa): push constants and bindings of their shaders.
//
// A motion vector is the screen-space offset, in pixels (x right, y down), from where a surface point is in
// this frame to where it was in the previous frame, both unjittered (FrameUniforms::unjitteredViewProjection
// and previousUnjitteredViewProjection): previous pixel = current pixel + motion. Stored R16G16_SFLOAT.
#ifndef SALAMANDER_TEMPORAL_TYPES_H
#define SALAMANDER_TEMPORAL_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

// camera_motion.comp and motion_view.comp, set 1: depth (sampled), the motion target (storage), and for the
// view the HDR image it overwrites (storage).
SHARED_CONST(uint, kCameraMotionDepthBinding, 0u);
SHARED_CONST(uint, kCameraMotionTargetBinding, 1u);
SHARED_CONST(uint, kMotionViewHdrBinding, 2u);

// object_motion.vert, set 1: the previous frame's positions of the posed vertices
// (GpuDeformation::previousPositions, vec4 each; a 16-byte placeholder for a scene that deforms nothing).
SHARED_CONST(uint, kObjectMotionPreviousBinding, 0u);

// Per draw of the object motion pass: the draw's world matrix this frame (as the G-buffer passes push it,
// so that gl_Position is bit-identical and the EQUAL depth test passes) and the rows of its affine world
// matrix the frame before (GpuDraw::previousWorld).
struct ObjectMotionPushConstants {
  mat4 model;
  vec4 previousModelRow0;
  vec4 previousModelRow1;
  vec4 previousModelRow2;
  uint deformed;          // 1: the draw's vertices are posed; their previous positions are in the buffer
  uint firstPosedVertex;  // the vertex buffer index of previous position 0
  uint padding0;
  uint padding1;
};
SHARED_CHECK(ObjectMotionPushConstants, 128);

// taa.comp, set 1.
SHARED_CONST(uint, kTaaCurrentBinding, 0u);         // this frame's HDR image (jittered), sampled (nearest)
SHARED_CONST(uint, kTaaHistoryBinding, 1u);         // the previous resolve, sampled (bilinear, clamp)
SHARED_CONST(uint, kTaaMotionBinding, 2u);          // this frame's motion vectors, sampled
SHARED_CONST(uint, kTaaPreviousMotionBinding, 3u);  // the previous frame's motion vectors, sampled
SHARED_CONST(uint, kTaaDepthBinding, 4u);           // this frame's depth, sampled
SHARED_CONST(uint, kTaaOutputBinding, 5u);          // the resolve (next frame's history), storage

struct TaaPushConstants {
  float stillWeight;        // the current frame's least weight where nothing moves (a long history)
  float movingWeight;       // ... where the motion is 2 pixels or more (less resampling blur kept)
  float velocityRejection;  // pixels: a history whose own motion differs more than this is disoccluded
  uint resetHistory;        // 1: no history (first frame, resize, camera cut): output = current
  uint padding0;
  uint padding1;
  uint padding2;
  uint padding3;
};
SHARED_CHECK(TaaPushConstants, 32);

SHARED_END

#endif
