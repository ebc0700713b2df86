// The Newell teapot's Bezier patches, as freeglut 3.4.0 ships them
// (src/fg_teapot_data.h: cpdata_teapot, patchdata_teapot). This is data, not
// code: Martin Newell's 1975 teapot, distributed by Philip Schneider (1990,
// archived by Juhana Kouhia as teasetorig.gz), public domain and widely
// reproduced. freeglut's edition removes duplicated control points, keeps
// one quadrant of the rotationally symmetric parts and one half of the
// mirror-symmetric ones, and adds a bottom; it is transcribed here exactly,
// because glutSolidTeapot's vertices are computed from these values.
#pragma once

namespace glint::teapot {

// The first six patches (rim, body x2, lid x2, bottom) are drawn in all four
// quadrants by rotation about y; the last four (handle x2, spout x2) twice,
// mirrored in z. Each row: 16 indices into kControlPoints, 4 x 4 row-major.
inline constexpr int kPatchCount = 10;
inline constexpr int kRotatedPatchCount = 6;
inline constexpr int kPatches[kPatchCount][16] = {
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},                            // rim
    {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27},                  // body
    {24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39},                  //
    {40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51},                  // lid
    {48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63},                  //
    {64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36},                  // bottom
    {73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88},                  // handle
    {85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100},                 //
    {101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116},  // spout
    {113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128},  //
};

// x, y, z in the teapot's own frame (z up; freeglut rotates it to y up).
inline constexpr float kControlPoints[129][3] = {
    {1.4f, 0.0f, 2.4f},           {1.4f, -0.784f, 2.4f},        {0.784f, -1.4f, 2.4f},
    {0.0f, -1.4f, 2.4f},          {1.3375f, 0.0f, 2.53125f},    {1.3375f, -0.749f, 2.53125f},
    {0.749f, -1.3375f, 2.53125f}, {0.0f, -1.3375f, 2.53125f},   {1.4375f, 0.0f, 2.53125f},
    {1.4375f, -0.805f, 2.53125f}, {0.805f, -1.4375f, 2.53125f}, {0.0f, -1.4375f, 2.53125f},
    {1.5f, 0.0f, 2.4f},           {1.5f, -0.84f, 2.4f},         {0.84f, -1.5f, 2.4f},
    {0.0f, -1.5f, 2.4f},          {1.75f, 0.0f, 1.875f},        {1.75f, -0.98f, 1.875f},
    {0.98f, -1.75f, 1.875f},      {0.0f, -1.75f, 1.875f},       {2.0f, 0.0f, 1.35f},
    {2.0f, -1.12f, 1.35f},        {1.12f, -2.0f, 1.35f},        {0.0f, -2.0f, 1.35f},
    {2.0f, 0.0f, 0.9f},           {2.0f, -1.12f, 0.9f},         {1.12f, -2.0f, 0.9f},
    {0.0f, -2.0f, 0.9f},          {2.0f, 0.0f, 0.45f},          {2.0f, -1.12f, 0.45f},
    {1.12f, -2.0f, 0.45f},        {0.0f, -2.0f, 0.45f},         {1.5f, 0.0f, 0.225f},
    {1.5f, -0.84f, 0.225f},       {0.84f, -1.5f, 0.225f},       {0.0f, -1.5f, 0.225f},
    {1.5f, 0.0f, 0.15f},          {1.5f, -0.84f, 0.15f},        {0.84f, -1.5f, 0.15f},
    {0.0f, -1.5f, 0.15f},         {0.0f, 0.0f, 3.15f},          {0.0f, -0.002f, 3.15f},
    {0.002f, 0.0f, 3.15f},        {0.8f, 0.0f, 3.15f},          {0.8f, -0.45f, 3.15f},
    {0.45f, -0.8f, 3.15f},        {0.0f, -0.8f, 3.15f},         {0.0f, 0.0f, 2.85f},
    {0.2f, 0.0f, 2.7f},           {0.2f, -0.112f, 2.7f},        {0.112f, -0.2f, 2.7f},
    {0.0f, -0.2f, 2.7f},          {0.4f, 0.0f, 2.55f},          {0.4f, -0.224f, 2.55f},
    {0.224f, -0.4f, 2.55f},       {0.0f, -0.4f, 2.55f},         {1.3f, 0.0f, 2.55f},
    {1.3f, -0.728f, 2.55f},       {0.728f, -1.3f, 2.55f},       {0.0f, -1.3f, 2.55f},
    {1.3f, 0.0f, 2.4f},           {1.3f, -0.728f, 2.4f},        {0.728f, -1.3f, 2.4f},
    {0.0f, -1.3f, 2.4f},          {0.0f, 0.0f, 0.0f},           {0.0f, -1.425f, 0.0f},
    {0.798f, -1.425f, 0.0f},      {1.425f, -0.798f, 0.0f},      {1.425f, 0.0f, 0.0f},
    {0.0f, -1.5f, 0.075f},        {0.84f, -1.5f, 0.075f},       {1.5f, -0.84f, 0.075f},
    {1.5f, 0.0f, 0.075f},         {-1.6f, 0.0f, 2.025f},        {-1.6f, -0.3f, 2.025f},
    {-1.5f, -0.3f, 2.25f},        {-1.5f, 0.0f, 2.25f},         {-2.3f, 0.0f, 2.025f},
    {-2.3f, -0.3f, 2.025f},       {-2.5f, -0.3f, 2.25f},        {-2.5f, 0.0f, 2.25f},
    {-2.7f, 0.0f, 2.025f},        {-2.7f, -0.3f, 2.025f},       {-3.0f, -0.3f, 2.25f},
    {-3.0f, 0.0f, 2.25f},         {-2.7f, 0.0f, 1.8f},          {-2.7f, -0.3f, 1.8f},
    {-3.0f, -0.3f, 1.8f},         {-3.0f, 0.0f, 1.8f},          {-2.7f, 0.0f, 1.575f},
    {-2.7f, -0.3f, 1.575f},       {-3.0f, -0.3f, 1.35f},        {-3.0f, 0.0f, 1.35f},
    {-2.5f, 0.0f, 1.125f},        {-2.5f, -0.3f, 1.125f},       {-2.65f, -0.3f, 0.9375f},
    {-2.65f, 0.0f, 0.9375f},      {-2.0f, 0.0f, 0.9f},          {-2.0f, -0.3f, 0.9f},
    {-1.9f, -0.3f, 0.6f},         {-1.9f, 0.0f, 0.6f},          {1.7f, 0.0f, 1.425f},
    {1.7f, -0.66f, 1.425f},       {1.7f, -0.66f, 0.6f},         {1.7f, 0.0f, 0.6f},
    {2.6f, 0.0f, 1.425f},         {2.6f, -0.66f, 1.425f},       {3.1f, -0.66f, 0.825f},
    {3.1f, 0.0f, 0.825f},         {2.3f, 0.0f, 2.1f},           {2.3f, -0.25f, 2.1f},
    {2.4f, -0.25f, 2.025f},       {2.4f, 0.0f, 2.025f},         {2.7f, 0.0f, 2.4f},
    {2.7f, -0.25f, 2.4f},         {3.3f, -0.25f, 2.4f},         {3.3f, 0.0f, 2.4f},
    {2.8f, 0.0f, 2.475f},         {2.8f, -0.25f, 2.475f},       {3.525f, -0.25f, 2.49375f},
    {3.525f, 0.0f, 2.49375f},     {2.9f, 0.0f, 2.475f},         {2.9f, -0.15f, 2.475f},
    {3.45f, -0.15f, 2.5125f},     {3.45f, 0.0f, 2.5125f},       {2.8f, 0.0f, 2.4f},
    {2.8f, -0.15f, 2.4f},         {3.2f, -0.15f, 2.4f},         {3.2f, 0.0f, 2.4f},
};

}  // namespace glint::teapot
