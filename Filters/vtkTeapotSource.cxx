// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTeapotSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStaticCleanPolyData.h"

#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkTeapotSource);

namespace
{
constexpr int NumberOfControlPoints = 306;

// The Utah teapot, Martin Newell (University of Utah, 1975), public domain: 306 control points
// in Newell's coordinates (Z up) and 32 bicubic Bezier patches of 16 control points each, given
// row by row (4 rows along u of 4 points along v), as 1-based indices into ControlPoints, exactly
// as in the classic listing. Typed in from that listing as reproduced in two independent
// programs, K-3D's Aqsis teapot plugin and DigiPen Institute of Technology's OpenGL teaching
// code, which agree to the digit. The bottom (patches 28-31) was not on Newell's original
// teapot; it is the later addition that those copies carry. Control points 205, 206, 216 and
// 223 are in the listing but no patch uses them.
constexpr double ControlPoints[NumberOfControlPoints][3] = {
  { 1.4, 0.0, 2.4 },            // 1
  { 1.4, -0.784, 2.4 },         // 2
  { 0.784, -1.4, 2.4 },         // 3
  { 0.0, -1.4, 2.4 },           // 4
  { 1.3375, 0.0, 2.53125 },     // 5
  { 1.3375, -0.749, 2.53125 },  // 6
  { 0.749, -1.3375, 2.53125 },  // 7
  { 0.0, -1.3375, 2.53125 },    // 8
  { 1.4375, 0.0, 2.53125 },     // 9
  { 1.4375, -0.805, 2.53125 },  // 10
  { 0.805, -1.4375, 2.53125 },  // 11
  { 0.0, -1.4375, 2.53125 },    // 12
  { 1.5, 0.0, 2.4 },            // 13
  { 1.5, -0.84, 2.4 },          // 14
  { 0.84, -1.5, 2.4 },          // 15
  { 0.0, -1.5, 2.4 },           // 16
  { -0.784, -1.4, 2.4 },        // 17
  { -1.4, -0.784, 2.4 },        // 18
  { -1.4, 0.0, 2.4 },           // 19
  { -0.749, -1.3375, 2.53125 }, // 20
  { -1.3375, -0.749, 2.53125 }, // 21
  { -1.3375, 0.0, 2.53125 },    // 22
  { -0.805, -1.4375, 2.53125 }, // 23
  { -1.4375, -0.805, 2.53125 }, // 24
  { -1.4375, 0.0, 2.53125 },    // 25
  { -0.84, -1.5, 2.4 },         // 26
  { -1.5, -0.84, 2.4 },         // 27
  { -1.5, 0.0, 2.4 },           // 28
  { -1.4, 0.784, 2.4 },         // 29
  { -0.784, 1.4, 2.4 },         // 30
  { 0.0, 1.4, 2.4 },            // 31
  { -1.3375, 0.749, 2.53125 },  // 32
  { -0.749, 1.3375, 2.53125 },  // 33
  { 0.0, 1.3375, 2.53125 },     // 34
  { -1.4375, 0.805, 2.53125 },  // 35
  { -0.805, 1.4375, 2.53125 },  // 36
  { 0.0, 1.4375, 2.53125 },     // 37
  { -1.5, 0.84, 2.4 },          // 38
  { -0.84, 1.5, 2.4 },          // 39
  { 0.0, 1.5, 2.4 },            // 40
  { 0.784, 1.4, 2.4 },          // 41
  { 1.4, 0.784, 2.4 },          // 42
  { 0.749, 1.3375, 2.53125 },   // 43
  { 1.3375, 0.749, 2.53125 },   // 44
  { 0.805, 1.4375, 2.53125 },   // 45
  { 1.4375, 0.805, 2.53125 },   // 46
  { 0.84, 1.5, 2.4 },           // 47
  { 1.5, 0.84, 2.4 },           // 48
  { 1.75, 0.0, 1.875 },         // 49
  { 1.75, -0.98, 1.875 },       // 50
  { 0.98, -1.75, 1.875 },       // 51
  { 0.0, -1.75, 1.875 },        // 52
  { 2.0, 0.0, 1.35 },           // 53
  { 2.0, -1.12, 1.35 },         // 54
  { 1.12, -2.0, 1.35 },         // 55
  { 0.0, -2.0, 1.35 },          // 56
  { 2.0, 0.0, 0.9 },            // 57
  { 2.0, -1.12, 0.9 },          // 58
  { 1.12, -2.0, 0.9 },          // 59
  { 0.0, -2.0, 0.9 },           // 60
  { -0.98, -1.75, 1.875 },      // 61
  { -1.75, -0.98, 1.875 },      // 62
  { -1.75, 0.0, 1.875 },        // 63
  { -1.12, -2.0, 1.35 },        // 64
  { -2.0, -1.12, 1.35 },        // 65
  { -2.0, 0.0, 1.35 },          // 66
  { -1.12, -2.0, 0.9 },         // 67
  { -2.0, -1.12, 0.9 },         // 68
  { -2.0, 0.0, 0.9 },           // 69
  { -1.75, 0.98, 1.875 },       // 70
  { -0.98, 1.75, 1.875 },       // 71
  { 0.0, 1.75, 1.875 },         // 72
  { -2.0, 1.12, 1.35 },         // 73
  { -1.12, 2.0, 1.35 },         // 74
  { 0.0, 2.0, 1.35 },           // 75
  { -2.0, 1.12, 0.9 },          // 76
  { -1.12, 2.0, 0.9 },          // 77
  { 0.0, 2.0, 0.9 },            // 78
  { 0.98, 1.75, 1.875 },        // 79
  { 1.75, 0.98, 1.875 },        // 80
  { 1.12, 2.0, 1.35 },          // 81
  { 2.0, 1.12, 1.35 },          // 82
  { 1.12, 2.0, 0.9 },           // 83
  { 2.0, 1.12, 0.9 },           // 84
  { 2.0, 0.0, 0.45 },           // 85
  { 2.0, -1.12, 0.45 },         // 86
  { 1.12, -2.0, 0.45 },         // 87
  { 0.0, -2.0, 0.45 },          // 88
  { 1.5, 0.0, 0.225 },          // 89
  { 1.5, -0.84, 0.225 },        // 90
  { 0.84, -1.5, 0.225 },        // 91
  { 0.0, -1.5, 0.225 },         // 92
  { 1.5, 0.0, 0.15 },           // 93
  { 1.5, -0.84, 0.15 },         // 94
  { 0.84, -1.5, 0.15 },         // 95
  { 0.0, -1.5, 0.15 },          // 96
  { -1.12, -2.0, 0.45 },        // 97
  { -2.0, -1.12, 0.45 },        // 98
  { -2.0, 0.0, 0.45 },          // 99
  { -0.84, -1.5, 0.225 },       // 100
  { -1.5, -0.84, 0.225 },       // 101
  { -1.5, 0.0, 0.225 },         // 102
  { -0.84, -1.5, 0.15 },        // 103
  { -1.5, -0.84, 0.15 },        // 104
  { -1.5, 0.0, 0.15 },          // 105
  { -2.0, 1.12, 0.45 },         // 106
  { -1.12, 2.0, 0.45 },         // 107
  { 0.0, 2.0, 0.45 },           // 108
  { -1.5, 0.84, 0.225 },        // 109
  { -0.84, 1.5, 0.225 },        // 110
  { 0.0, 1.5, 0.225 },          // 111
  { -1.5, 0.84, 0.15 },         // 112
  { -0.84, 1.5, 0.15 },         // 113
  { 0.0, 1.5, 0.15 },           // 114
  { 1.12, 2.0, 0.45 },          // 115
  { 2.0, 1.12, 0.45 },          // 116
  { 0.84, 1.5, 0.225 },         // 117
  { 1.5, 0.84, 0.225 },         // 118
  { 0.84, 1.5, 0.15 },          // 119
  { 1.5, 0.84, 0.15 },          // 120
  { -1.6, 0.0, 2.025 },         // 121
  { -1.6, -0.3, 2.025 },        // 122
  { -1.5, -0.3, 2.25 },         // 123
  { -1.5, 0.0, 2.25 },          // 124
  { -2.3, 0.0, 2.025 },         // 125
  { -2.3, -0.3, 2.025 },        // 126
  { -2.5, -0.3, 2.25 },         // 127
  { -2.5, 0.0, 2.25 },          // 128
  { -2.7, 0.0, 2.025 },         // 129
  { -2.7, -0.3, 2.025 },        // 130
  { -3.0, -0.3, 2.25 },         // 131
  { -3.0, 0.0, 2.25 },          // 132
  { -2.7, 0.0, 1.8 },           // 133
  { -2.7, -0.3, 1.8 },          // 134
  { -3.0, -0.3, 1.8 },          // 135
  { -3.0, 0.0, 1.8 },           // 136
  { -1.5, 0.3, 2.25 },          // 137
  { -1.6, 0.3, 2.025 },         // 138
  { -2.5, 0.3, 2.25 },          // 139
  { -2.3, 0.3, 2.025 },         // 140
  { -3.0, 0.3, 2.25 },          // 141
  { -2.7, 0.3, 2.025 },         // 142
  { -3.0, 0.3, 1.8 },           // 143
  { -2.7, 0.3, 1.8 },           // 144
  { -2.7, 0.0, 1.575 },         // 145
  { -2.7, -0.3, 1.575 },        // 146
  { -3.0, -0.3, 1.35 },         // 147
  { -3.0, 0.0, 1.35 },          // 148
  { -2.5, 0.0, 1.125 },         // 149
  { -2.5, -0.3, 1.125 },        // 150
  { -2.65, -0.3, 0.9375 },      // 151
  { -2.65, 0.0, 0.9375 },       // 152
  { -2.0, -0.3, 0.9 },          // 153
  { -1.9, -0.3, 0.6 },          // 154
  { -1.9, 0.0, 0.6 },           // 155
  { -3.0, 0.3, 1.35 },          // 156
  { -2.7, 0.3, 1.575 },         // 157
  { -2.65, 0.3, 0.9375 },       // 158
  { -2.5, 0.3, 1.125 },         // 159
  { -1.9, 0.3, 0.6 },           // 160
  { -2.0, 0.3, 0.9 },           // 161
  { 1.7, 0.0, 1.425 },          // 162
  { 1.7, -0.66, 1.425 },        // 163
  { 1.7, -0.66, 0.6 },          // 164
  { 1.7, 0.0, 0.6 },            // 165
  { 2.6, 0.0, 1.425 },          // 166
  { 2.6, -0.66, 1.425 },        // 167
  { 3.1, -0.66, 0.825 },        // 168
  { 3.1, 0.0, 0.825 },          // 169
  { 2.3, 0.0, 2.1 },            // 170
  { 2.3, -0.25, 2.1 },          // 171
  { 2.4, -0.25, 2.025 },        // 172
  { 2.4, 0.0, 2.025 },          // 173
  { 2.7, 0.0, 2.4 },            // 174
  { 2.7, -0.25, 2.4 },          // 175
  { 3.3, -0.25, 2.4 },          // 176
  { 3.3, 0.0, 2.4 },            // 177
  { 1.7, 0.66, 0.6 },           // 178
  { 1.7, 0.66, 1.425 },         // 179
  { 3.1, 0.66, 0.825 },         // 180
  { 2.6, 0.66, 1.425 },         // 181
  { 2.4, 0.25, 2.025 },         // 182
  { 2.3, 0.25, 2.1 },           // 183
  { 3.3, 0.25, 2.4 },           // 184
  { 2.7, 0.25, 2.4 },           // 185
  { 2.8, 0.0, 2.475 },          // 186
  { 2.8, -0.25, 2.475 },        // 187
  { 3.525, -0.25, 2.49375 },    // 188
  { 3.525, 0.0, 2.49375 },      // 189
  { 2.9, 0.0, 2.475 },          // 190
  { 2.9, -0.15, 2.475 },        // 191
  { 3.45, -0.15, 2.5125 },      // 192
  { 3.45, 0.0, 2.5125 },        // 193
  { 2.8, 0.0, 2.4 },            // 194
  { 2.8, -0.15, 2.4 },          // 195
  { 3.2, -0.15, 2.4 },          // 196
  { 3.2, 0.0, 2.4 },            // 197
  { 3.525, 0.25, 2.49375 },     // 198
  { 2.8, 0.25, 2.475 },         // 199
  { 3.45, 0.15, 2.5125 },       // 200
  { 2.9, 0.15, 2.475 },         // 201
  { 3.2, 0.15, 2.4 },           // 202
  { 2.8, 0.15, 2.4 },           // 203
  { 0.0, 0.0, 3.15 },           // 204
  { 0.0, -0.002, 3.15 },        // 205
  { 0.002, 0.0, 3.15 },         // 206
  { 0.8, 0.0, 3.15 },           // 207
  { 0.8, -0.45, 3.15 },         // 208
  { 0.45, -0.8, 3.15 },         // 209
  { 0.0, -0.8, 3.15 },          // 210
  { 0.0, 0.0, 2.85 },           // 211
  { 0.2, 0.0, 2.7 },            // 212
  { 0.2, -0.112, 2.7 },         // 213
  { 0.112, -0.2, 2.7 },         // 214
  { 0.0, -0.2, 2.7 },           // 215
  { -0.002, 0.0, 3.15 },        // 216
  { -0.45, -0.8, 3.15 },        // 217
  { -0.8, -0.45, 3.15 },        // 218
  { -0.8, 0.0, 3.15 },          // 219
  { -0.112, -0.2, 2.7 },        // 220
  { -0.2, -0.112, 2.7 },        // 221
  { -0.2, 0.0, 2.7 },           // 222
  { 0.0, 0.002, 3.15 },         // 223
  { -0.8, 0.45, 3.15 },         // 224
  { -0.45, 0.8, 3.15 },         // 225
  { 0.0, 0.8, 3.15 },           // 226
  { -0.2, 0.112, 2.7 },         // 227
  { -0.112, 0.2, 2.7 },         // 228
  { 0.0, 0.2, 2.7 },            // 229
  { 0.45, 0.8, 3.15 },          // 230
  { 0.8, 0.45, 3.15 },          // 231
  { 0.112, 0.2, 2.7 },          // 232
  { 0.2, 0.112, 2.7 },          // 233
  { 0.4, 0.0, 2.55 },           // 234
  { 0.4, -0.224, 2.55 },        // 235
  { 0.224, -0.4, 2.55 },        // 236
  { 0.0, -0.4, 2.55 },          // 237
  { 1.3, 0.0, 2.55 },           // 238
  { 1.3, -0.728, 2.55 },        // 239
  { 0.728, -1.3, 2.55 },        // 240
  { 0.0, -1.3, 2.55 },          // 241
  { 1.3, 0.0, 2.4 },            // 242
  { 1.3, -0.728, 2.4 },         // 243
  { 0.728, -1.3, 2.4 },         // 244
  { 0.0, -1.3, 2.4 },           // 245
  { -0.224, -0.4, 2.55 },       // 246
  { -0.4, -0.224, 2.55 },       // 247
  { -0.4, 0.0, 2.55 },          // 248
  { -0.728, -1.3, 2.55 },       // 249
  { -1.3, -0.728, 2.55 },       // 250
  { -1.3, 0.0, 2.55 },          // 251
  { -0.728, -1.3, 2.4 },        // 252
  { -1.3, -0.728, 2.4 },        // 253
  { -1.3, 0.0, 2.4 },           // 254
  { -0.4, 0.224, 2.55 },        // 255
  { -0.224, 0.4, 2.55 },        // 256
  { 0.0, 0.4, 2.55 },           // 257
  { -1.3, 0.728, 2.55 },        // 258
  { -0.728, 1.3, 2.55 },        // 259
  { 0.0, 1.3, 2.55 },           // 260
  { -1.3, 0.728, 2.4 },         // 261
  { -0.728, 1.3, 2.4 },         // 262
  { 0.0, 1.3, 2.4 },            // 263
  { 0.224, 0.4, 2.55 },         // 264
  { 0.4, 0.224, 2.55 },         // 265
  { 0.728, 1.3, 2.55 },         // 266
  { 1.3, 0.728, 2.55 },         // 267
  { 0.728, 1.3, 2.4 },          // 268
  { 1.3, 0.728, 2.4 },          // 269
  { 0.0, 0.0, 0.0 },            // 270
  { 1.5, 0.0, 0.15 },           // 271
  { 1.5, 0.84, 0.15 },          // 272
  { 0.84, 1.5, 0.15 },          // 273
  { 0.0, 1.5, 0.15 },           // 274
  { 1.5, 0.0, 0.075 },          // 275
  { 1.5, 0.84, 0.075 },         // 276
  { 0.84, 1.5, 0.075 },         // 277
  { 0.0, 1.5, 0.075 },          // 278
  { 1.425, 0.0, 0.0 },          // 279
  { 1.425, 0.798, 0.0 },        // 280
  { 0.798, 1.425, 0.0 },        // 281
  { 0.0, 1.425, 0.0 },          // 282
  { -0.84, 1.5, 0.15 },         // 283
  { -1.5, 0.84, 0.15 },         // 284
  { -1.5, 0.0, 0.15 },          // 285
  { -0.84, 1.5, 0.075 },        // 286
  { -1.5, 0.84, 0.075 },        // 287
  { -1.5, 0.0, 0.075 },         // 288
  { -0.798, 1.425, 0.0 },       // 289
  { -1.425, 0.798, 0.0 },       // 290
  { -1.425, 0.0, 0.0 },         // 291
  { -1.5, -0.84, 0.15 },        // 292
  { -0.84, -1.5, 0.15 },        // 293
  { 0.0, -1.5, 0.15 },          // 294
  { -1.5, -0.84, 0.075 },       // 295
  { -0.84, -1.5, 0.075 },       // 296
  { 0.0, -1.5, 0.075 },         // 297
  { -1.425, -0.798, 0.0 },      // 298
  { -0.798, -1.425, 0.0 },      // 299
  { 0.0, -1.425, 0.0 },         // 300
  { 0.84, -1.5, 0.15 },         // 301
  { 1.5, -0.84, 0.15 },         // 302
  { 0.84, -1.5, 0.075 },        // 303
  { 1.5, -0.84, 0.075 },        // 304
  { 0.798, -1.425, 0.0 },       // 305
  { 1.425, -0.798, 0.0 },       // 306
};

constexpr int PatchControlPoints[vtkTeapotSource::NumberOfPatches][16] = {
  { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16 },                          // 0 rim
  { 4, 17, 18, 19, 8, 20, 21, 22, 12, 23, 24, 25, 16, 26, 27, 28 },                   // 1 rim
  { 19, 29, 30, 31, 22, 32, 33, 34, 25, 35, 36, 37, 28, 38, 39, 40 },                 // 2 rim
  { 31, 41, 42, 1, 34, 43, 44, 5, 37, 45, 46, 9, 40, 47, 48, 13 },                    // 3 rim
  { 13, 14, 15, 16, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60 },                 // 4 body
  { 16, 26, 27, 28, 52, 61, 62, 63, 56, 64, 65, 66, 60, 67, 68, 69 },                 // 5 body
  { 28, 38, 39, 40, 63, 70, 71, 72, 66, 73, 74, 75, 69, 76, 77, 78 },                 // 6 body
  { 40, 47, 48, 13, 72, 79, 80, 49, 75, 81, 82, 53, 78, 83, 84, 57 },                 // 7 body
  { 57, 58, 59, 60, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96 },                 // 8 body
  { 60, 67, 68, 69, 88, 97, 98, 99, 92, 100, 101, 102, 96, 103, 104, 105 },           // 9 body
  { 69, 76, 77, 78, 99, 106, 107, 108, 102, 109, 110, 111, 105, 112, 113, 114 },      // 10 body
  { 78, 83, 84, 57, 108, 115, 116, 85, 111, 117, 118, 89, 114, 119, 120, 93 },        // 11 body
  { 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136 }, // 12 handle
  { 124, 137, 138, 121, 128, 139, 140, 125, 132, 141, 142, 129, 136, 143, 144, 133 }, // 13 handle
  { 133, 134, 135, 136, 145, 146, 147, 148, 149, 150, 151, 152, 69, 153, 154, 155 },  // 14 handle
  { 136, 143, 144, 133, 148, 156, 157, 145, 152, 158, 159, 149, 155, 160, 161, 69 },  // 15 handle
  { 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177 }, // 16 spout
  { 165, 178, 179, 162, 169, 180, 181, 166, 173, 182, 183, 170, 177, 184, 185, 174 }, // 17 spout
  { 174, 175, 176, 177, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197 }, // 18 spout
  { 177, 184, 185, 174, 189, 198, 199, 186, 193, 200, 201, 190, 197, 202, 203, 194 }, // 19 spout
  { 204, 204, 204, 204, 207, 208, 209, 210, 211, 211, 211, 211, 212, 213, 214, 215 }, // 20 lid
  { 204, 204, 204, 204, 210, 217, 218, 219, 211, 211, 211, 211, 215, 220, 221, 222 }, // 21 lid
  { 204, 204, 204, 204, 219, 224, 225, 226, 211, 211, 211, 211, 222, 227, 228, 229 }, // 22 lid
  { 204, 204, 204, 204, 226, 230, 231, 207, 211, 211, 211, 211, 229, 232, 233, 212 }, // 23 lid
  { 212, 213, 214, 215, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245 }, // 24 lid
  { 215, 220, 221, 222, 237, 246, 247, 248, 241, 249, 250, 251, 245, 252, 253, 254 }, // 25 lid
  { 222, 227, 228, 229, 248, 255, 256, 257, 251, 258, 259, 260, 254, 261, 262, 263 }, // 26 lid
  { 229, 232, 233, 212, 257, 264, 265, 234, 260, 266, 267, 238, 263, 268, 269, 242 }, // 27 lid
  { 270, 270, 270, 270, 279, 280, 281, 282, 275, 276, 277, 278, 271, 272, 273, 274 }, // 28 bottom
  { 270, 270, 270, 270, 282, 289, 290, 291, 278, 286, 287, 288, 274, 283, 284, 285 }, // 29 bottom
  { 270, 270, 270, 270, 291, 298, 299, 300, 288, 295, 296, 297, 285, 292, 293, 294 }, // 30 bottom
  { 270, 270, 270, 270, 300, 305, 306, 279, 297, 303, 304, 275, 294, 301, 302, 271 }, // 31 bottom
};

// Where the derivatives' cross product is shorter than this (relative to the patch size), the
// normal is taken NormalStep inside the patch instead.
constexpr double DegenerateNormalLength = 1e-10;
constexpr double NormalStep = 1e-4;
// Seam points of neighbouring patches agree to rounding; this absolute tolerance (in Newell's
// units, the pot is about 6 wide) merges them and nothing else: the closest distinct samples,
// next to the lid's pole at the highest resolution, are about 1e-3 apart.
constexpr double MergeTolerance = 1e-5;

using Vector = std::array<double, 3>;

/**
 * The cubic Bernstein polynomials and their derivatives at t.
 */
void Bernstein(double t, double b[4], double db[4])
{
  const double s = 1.0 - t;
  b[0] = s * s * s;
  b[1] = 3.0 * t * s * s;
  b[2] = 3.0 * t * t * s;
  b[3] = t * t * t;
  db[0] = -3.0 * s * s;
  db[1] = 3.0 * s * s - 6.0 * t * s;
  db[2] = 6.0 * t * s - 3.0 * t * t;
  db[3] = 3.0 * t * t;
}

/**
 * One patch's 16 control points turned to Y up: (x, y, z) becomes (x, z, -y), a rotation, so
 * cross products and the outward side are kept.
 */
struct Patch
{
  Vector Control[4][4];

  explicit Patch(int patch)
  {
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        const double* p = ControlPoints[PatchControlPoints[patch][4 * i + j] - 1];
        this->Control[i][j] = { p[0], p[2], -p[1] };
      }
    }
  }

  /**
   * Position and partial derivatives from Bernstein values along u (bu, dbu) and v (bv, dbv).
   */
  void Evaluate(const double bu[4],
    const double dbu[4],
    const double bv[4],
    const double dbv[4],
    Vector& position,
    Vector& du,
    Vector& dv) const
  {
    position = du = dv = { 0.0, 0.0, 0.0 };
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        for (int k = 0; k < 3; ++k)
        {
          const double c = this->Control[i][j][k];
          position[k] += bu[i] * bv[j] * c;
          du[k] += dbu[i] * bv[j] * c;
          dv[k] += bu[i] * dbv[j] * c;
        }
      }
    }
  }

  /**
   * The outward normal, not normalized. Newell's patches are all wound so that dP/du x dP/dv
   * points into the pot, hence dP/dv x dP/du.
   */
  static Vector Normal(const Vector& du, const Vector& dv)
  {
    Vector n;
    vtkMath::Cross(dv.data(), du.data(), n.data());
    return n;
  }

  /**
   * The normal at (u, v) evaluated afresh; used at degenerate samples with (u, v) moved inside.
   */
  Vector NormalAt(double u, double v) const
  {
    double bu[4], dbu[4], bv[4], dbv[4];
    Bernstein(u, bu, dbu);
    Bernstein(v, bv, dbv);
    Vector position, du, dv;
    this->Evaluate(bu, dbu, bv, dbv, position, du, dv);
    return Normal(du, dv);
  }

  /**
   * Whether the side of the patch at u = 0 (side 0), u = 1 (1), v = 0 (2) or v = 1 (3) is a
   * single point, as at the poles of the lid and the bottom.
   */
  bool IsCollapsed(int side, Vector& point) const
  {
    auto at = [side](int n) -> std::array<int, 2>
    {
      switch (side)
      {
        case 0:
          return { 0, n };
        case 1:
          return { 3, n };
        case 2:
          return { n, 0 };
        default:
          return { n, 3 };
      }
    };
    const auto first = at(0);
    point = this->Control[first[0]][first[1]];
    for (int n = 1; n < 4; ++n)
    {
      const auto other = at(n);
      if (this->Control[other[0]][other[1]] != point)
      {
        return false;
      }
    }
    return true;
  }
};

/**
 * Samples every patch on a (resolution + 1)^2 grid into points and normals; patch p's samples
 * are the block starting at p (resolution + 1)^2, row by row along u.
 */
class PatchSampler
{
public:
  PatchSampler(int resolution, float* points, float* normals)
    : Resolution(resolution)
    , Points(points)
    , Normals(normals)
  {
    const int samples = resolution + 1;
    this->B.resize(samples);
    this->DB.resize(samples);
    for (int s = 0; s < samples; ++s)
    {
      Bernstein(static_cast<double>(s) / resolution, this->B[s].data(), this->DB[s].data());
    }
  }

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType patch = begin; patch < end; ++patch)
    {
      this->SamplePatch(static_cast<int>(patch));
    }
  }

private:
  void SamplePatch(int patchIndex) const
  {
    const Patch patch(patchIndex);
    const int samples = this->Resolution + 1;
    const vtkIdType first = static_cast<vtkIdType>(patchIndex) * samples * samples;

    // Collapsed sides get exactly their one point, so that the degenerate triangles there can be
    // recognized by equal coordinates.
    bool collapsed[4];
    Vector pole[4];
    for (int side = 0; side < 4; ++side)
    {
      collapsed[side] = patch.IsCollapsed(side, pole[side]);
    }
    double size = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      double low = patch.Control[0][0][k], high = low;
      for (const auto& row : patch.Control)
      {
        for (const auto& c : row)
        {
          low = std::min(low, c[k]);
          high = std::max(high, c[k]);
        }
      }
      size = std::max(size, high - low);
    }

    for (int i = 0; i < samples; ++i)
    {
      for (int j = 0; j < samples; ++j)
      {
        Vector position, du, dv;
        patch.Evaluate(this->B[i].data(),
          this->DB[i].data(),
          this->B[j].data(),
          this->DB[j].data(),
          position,
          du,
          dv);
        const int side = i == 0 ? 0 : i == this->Resolution ? 1 : -1;
        const int sideV = j == 0 ? 2 : j == this->Resolution ? 3 : -1;
        if (side >= 0 && collapsed[side])
        {
          position = pole[side];
        }
        else if (sideV >= 0 && collapsed[sideV])
        {
          position = pole[sideV];
        }

        Vector normal = Patch::Normal(du, dv);
        if (vtkMath::Norm(normal.data()) <= DegenerateNormalLength * size * size)
        {
          // A pole: step inside the patch, towards its middle.
          const double u = static_cast<double>(i) / this->Resolution;
          const double v = static_cast<double>(j) / this->Resolution;
          normal = patch.NormalAt(
            u < 0.5 ? u + NormalStep : u - NormalStep, v < 0.5 ? v + NormalStep : v - NormalStep);
        }
        vtkMath::Normalize(normal.data());

        const vtkIdType id = first + static_cast<vtkIdType>(i) * samples + j;
        for (int k = 0; k < 3; ++k)
        {
          this->Points[3 * id + k] = static_cast<float>(position[k]);
          this->Normals[3 * id + k] = static_cast<float>(normal[k]);
        }
      }
    }
  }

  int Resolution;
  float* Points;
  float* Normals;
  std::vector<std::array<double, 4>> B;
  std::vector<std::array<double, 4>> DB;
};

bool SamePoint(const float* points, vtkIdType a, vtkIdType b)
{
  return points[3 * a] == points[3 * b] && points[3 * a + 1] == points[3 * b + 1] &&
    points[3 * a + 2] == points[3 * b + 2];
}
}

//------------------------------------------------------------------------------
vtkTeapotSource::vtkTeapotSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkTeapotSource::~vtkTeapotSource() = default;

//------------------------------------------------------------------------------
int vtkTeapotSource::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector),
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("The output is missing or is not a vtkPolyData.");
    return 0;
  }

  const int resolution = this->Resolution;
  const int samples = resolution + 1;
  const vtkIdType pointsPerPatch = static_cast<vtkIdType>(samples) * samples;
  const vtkIdType numberOfPoints = NumberOfPatches * pointsPerPatch;

  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(numberOfPoints);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(numberOfPoints);
  float* xyz = coordinates->GetPointer(0);
  PatchSampler sampler(resolution, xyz, normals->GetPointer(0));
  vtkSMPTools::For(0, NumberOfPatches, sampler);

  // Two triangles per grid cell, wound like the outward normals: a, d, c and a, c, b with
  // a = (i, j), b = (i + 1, j), c = (i + 1, j + 1), d = (i, j + 1). Triangles with two
  // coincident corners (at the poles) are dropped.
  const vtkIdType maximumTriangles = 2 * NumberOfPatches * resolution * resolution;
  std::vector<vtkIdType> connectivity;
  connectivity.reserve(3 * maximumTriangles);
  vtkNew<vtkIntArray> patchIds;
  patchIds->SetName("PatchId");
  patchIds->Allocate(maximumTriangles);
  auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c, int patch)
  {
    if (SamePoint(xyz, a, b) || SamePoint(xyz, b, c) || SamePoint(xyz, c, a))
    {
      return;
    }
    connectivity.insert(connectivity.end(), { a, b, c });
    patchIds->InsertNextValue(patch);
  };
  for (int patch = 0; patch < NumberOfPatches; ++patch)
  {
    const vtkIdType first = patch * pointsPerPatch;
    for (int i = 0; i < resolution; ++i)
    {
      for (int j = 0; j < resolution; ++j)
      {
        const vtkIdType a = first + i * samples + j;
        const vtkIdType b = a + samples;
        const vtkIdType c = b + 1;
        const vtkIdType d = a + 1;
        addTriangle(a, d, c, patch);
        addTriangle(a, c, b, patch);
      }
    }
  }

  const vtkIdType numberOfTriangles = static_cast<vtkIdType>(connectivity.size() / 3);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(numberOfTriangles + 1);
  for (vtkIdType t = 0; t <= numberOfTriangles; ++t)
  {
    offsets->SetValue(t, 3 * t);
  }
  vtkNew<vtkIdTypeArray> connectivityArray;
  connectivityArray->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
  std::copy(connectivity.begin(), connectivity.end(), connectivityArray->GetPointer(0));
  vtkNew<vtkCellArray> triangles;
  triangles->SetData(offsets, connectivityArray);

  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkNew<vtkPolyData> teapot;
  teapot->SetPoints(points);
  teapot->SetPolys(triangles);
  teapot->GetPointData()->SetNormals(normals);
  teapot->GetCellData()->AddArray(patchIds);

  if (this->MergePoints)
  {
    vtkNew<vtkStaticCleanPolyData> merge;
    merge->SetInputData(teapot);
    merge->ToleranceIsAbsoluteOn();
    merge->SetAbsoluteTolerance(MergeTolerance);
    merge->ConvertLinesToPointsOff();
    merge->ConvertPolysToLinesOff();
    merge->ConvertStripsToPolysOff();
    merge->Update();
    output->ShallowCopy(merge->GetOutput());
  }
  else
  {
    output->ShallowCopy(teapot);
  }

  if (this->Centered && output->GetNumberOfPoints() > 0)
  {
    double bounds[6];
    output->GetPoints()->GetBounds(bounds);
    const double center[3] = {
      0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
    };
    vtkDataArray* data = output->GetPoints()->GetData();
    for (vtkIdType id = 0; id < data->GetNumberOfTuples(); ++id)
    {
      for (int k = 0; k < 3; ++k)
      {
        data->SetComponent(id, k, data->GetComponent(id, k) - center[k]);
      }
    }
    output->GetPoints()->Modified();
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkTeapotSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "MergePoints: " << (this->MergePoints ? "On" : "Off") << "\n";
  os << indent << "Centered: " << (this->Centered ? "On" : "Off") << "\n";
}
