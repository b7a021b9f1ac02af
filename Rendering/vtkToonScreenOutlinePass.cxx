// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkToonScreenOutlinePass.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkToonDistanceMapping.h"
#include "vtkToonDistanceReference.h"
#include "vtkToonOutlineActor.h"

#include "vtkToonMappingDec.h"
#include "vtkToonScreenCommon.h"
#include "vtkToonScreenEdgesFS.h"
#include "vtkToonScreenInkFS.h"
#include "vtkToonScreenNormalsFS.h"
#include "vtkToonScreenSpreadFS.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

// How the lines are found, and why this way (the header states what they are):
//
// - Normals come from the depth picture, not from the mappers: the pass then adds nothing
//   to any prop's shader (the painter and the outline actors keep their shaders, none is
//   rebuilt when the pass is installed), and the normal is the surface's geometric one, so
//   flat and smooth shading give the same lines. The one-sided differences are taken from
//   the side where window depth continues straight (it is affine over a plane), so pixels
//   next to an edge keep their own facet's normal.
// - Depth jumps are judged as distances off the tangent plane, in view space, relative to
//   the camera distance: a surface seen at a grazing angle has large depth steps between
//   pixels but none off its plane, and the raw depth buffer's non-linear scale never enters.
// - The widening is a separable disc dilation (stages 3 and 4): exact for any mix of
//   widths, with a cost of 2 (2R + 1) texel reads per pixel for the widest radius R
//   (floor(widest / 2): a line reaches no farther). Jump flooding would cost log2(R) passes
//   of 9 reads whatever the width, but keeps only the nearest seed, which is wrong where a
//   thin line passes near a thick one; for the widths outlines use (up to 16 pixels by
//   default, 64 at most) the dilation is cheaper or even. Narrow lines (below about 4.5
//   pixels, the default mapping's) skip stage 3: the ink stage reads the disc of seeds
//   itself, 13 texels at most, the same lines for a stage less.
//
// - Every draw into the pass's own textures sets the viewport to the whole texture, and
//   its scissor box to the part searched (below). vtkOpenGLFramebufferObject::
//   StartNonOrtho() (VTK 9.1 and 9.2) binds and checks the framebuffer but leaves the
//   viewport alone (Start() would set it), and vtkCameraPass puts the viewport back as it found it after the
//   delegate. A window's first frame can find the viewport at 1 x 1 (read back from GL in
//   an offscreen window on llvmpipe: cache and GL agree), so the stages drew one pixel each
//   and the ink stage, which sets its viewport, read normals, seeds and row budgets never
//   written: the whole picture inked. Later frames found the viewport the previous frame
//   had left, the renderer's size, which hid it. TestToonOutlineScreenWidth measures the
//   first frame, and compares it with the second.
//
// - Where the props are: with RestrictToPropBounds the stages search only the screen
//   rectangle of the visible props' bounds (widened as the header says), by scissor box and
//   by a rectangle the shaders read as the picture's edge (toonInside), so texels left from
//   an earlier frame outside it are never read. On a software GL such as llvmpipe each
//   searched pixel costs CPU time: an object covering a third of the picture costs a third.
//
// Five textures at the renderer's size: the delegate's colour (RGBA8) and depth (32-bit
// fixed point, the format of the render window's own framebuffer, so that one
// glBlitFramebuffer copies both into it; its texels read as floats of 24 bits, as a 32-bit
// float depth would be near the far plane), normals with the depth beside them (RGBA32F:
// the edges stage reads one texel per pixel), seeds and row budgets (R32F).
//
// Where the time goes (llvmpipe, 800x600, 2 cores shared with other work; each fragment
// costs CPU there): the ink stage used to copy the delegate's colour and depth through a
// full-screen fragment shader writing gl_FragDepth, every pixel. The pass now blits both
// into the renderer's framebuffer right after the delegate (a copy, no fragment shading),
// and the ink stage discards every fragment without a line, with the depth test off. Where
// the blit is refused (the destination's depth or sample count differs from the pass's,
// glBlitFramebuffer's GL_INVALID_OPERATION), the pass notes it and goes back to the copying
// ink stage for good: the same picture, at the former cost.
//
// Measured per stage (glFinish after each, getrusage; 100k-triangle sphere, 34% of the
// picture searched): a stage costs about 2.9 ms of CPU time whatever it reads, and each
// texel read per pixel about 0.55 ms more (an RGBA32F texel about 0.9 ms); between stages
// the rasterizer threads wait for the main thread. Hence: the edges stage reads normals and
// depth as one texel (5 reads, not 10: 8.4 -> 7.4 ms CPU); the ink stage over the blitted
// picture is a program of its own that neither reads the delegate's colour and depth nor
// writes gl_FragDepth (6.4 -> 5.5 ms); narrow lines skip the spread stage (spread and ink
// 10.5 ms -> the disc ink 7.1 ms). The four stages took 27 ms of CPU time, the three 22.
//
// Counted with callgrind (llvmpipe in one thread; build/bin/toon-actor-frames
// --kind=painter+screen, less --kind=painter, 100k triangles, 800x600, no multisampling: its
// header has the command), the stages cost 171.6M instructions a frame; the normals stage
// computing the view position of the chosen side only (both were computed, as a CPU
// rasteriser runs both sides of a branch), the usual projection's inverse read in a few
// entries rather than as a matrix (vtkToonScreenCommon.glsl), and reads clamped into the
// rectangle instead of tested against it: 155.3M (-9.5%). Without those changes the stages
// counted: normals 43M, edges 50M, ink 42M beyond a read a pixel each, most of it texel
// reads (an R32F read costs about 90 instructions per 8 pixels there).

vtkStandardNewMacro(vtkToonScreenOutlinePass);

namespace
{
// The default width mapping, as vtkToonOutlineActor's: K / d pixels clamped to [1, 4].
constexpr double DefaultWidthK = 12.0;
constexpr double DefaultMinimumWidth = 1.0;
constexpr double DefaultMaximumWidth = 4.0;
// The tag each stage's source has for vtkToonScreenCommon.glsl, and the edges stage's for
// the distance mapping (vtkToonMappingDec.glsl, shared with the painter).
constexpr const char* CommonTag = "//TOON::ScreenCommon::Dec";
constexpr const char* MappingTag = "//TOON::Mapping::Dec";
// The ink stage's tag for its variant that also copies the delegate's picture.
constexpr const char* InkTag = "//TOON::ScreenInk::Dec";
// Lines whose squared half-width is at most DiscReach (widths below sqrt(20), about 4.47:
// the default mapping's 4 included) are inked from the disc of seeds around each pixel,
// DiscReads[reach] texels (vtkToonScreenInkFS.glsl's table), without the spread stage.
constexpr int DiscReach = 4;
constexpr int DiscReads[DiscReach + 1] = { 1, 5, 9, 9, 13 };

enum Stage
{
  NormalsStage = 0,
  EdgesStage,
  SpreadStage,
  InkStage,     // over the blitted picture
  CopyInkStage, // writes the picture too (the blit refused)
  NumberOfStages
};

const char* StageSource(int stage)
{
  switch (stage)
  {
    case NormalsStage:
      return vtkToonScreenNormalsFS;
    case EdgesStage:
      return vtkToonScreenEdgesFS;
    case SpreadStage:
      return vtkToonScreenSpreadFS;
    default: // InkStage, CopyInkStage
      return vtkToonScreenInkFS;
  }
}

/**
 * Whether an inverse projection (normalized device to view coordinates) has the form of a
 * VTK camera's perspective or parallel projection, on or off axis: view x from device x
 * alone, y from y alone, z and w from the depth alone (all other entries zero).
 */
bool HasUsualProjectionForm(vtkMatrix4x4* inverse)
{
  const auto& m = inverse->Element;
  return m[0][1] == 0.0 && m[0][2] == 0.0 && m[1][0] == 0.0 && m[1][2] == 0.0 &&
    m[2][0] == 0.0 && m[2][1] == 0.0 && m[3][0] == 0.0 && m[3][1] == 0.0;
}

/**
 * The pixels [x0, x1) x [y0, y1) of a w x h picture where the renderer's visible props are,
 * widened by `margin` pixels: the screen rectangle of their bounds' corners; the whole
 * picture when a corner is at or behind the camera's plane, an empty one when no prop is
 * visible.
 */
std::array<int, 4> PropRectangle(vtkRenderer* renderer, int w, int h, int margin)
{
  const std::array<int, 4> whole = { 0, 0, w, h };
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  if (!vtkMath::AreBoundsInitialized(bounds))
  {
    return { 0, 0, 0, 0 };
  }
  vtkMatrix4x4* toClip = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    renderer->GetTiledAspectRatio(), -1.0, 1.0);
  double low[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double high[2] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double world[4] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)],
      bounds[4 + ((corner >> 2) & 1)], 1.0 };
    double clip[4];
    toClip->MultiplyPoint(world, clip);
    if (clip[3] <= 1e-12 * (std::abs(clip[0]) + std::abs(clip[1]) + std::abs(clip[2]) + 1.0))
    {
      return whole;
    }
    for (int axis = 0; axis < 2; ++axis)
    {
      const double pixel = (0.5 * clip[axis] / clip[3] + 0.5) * (axis ? h : w);
      low[axis] = std::min(low[axis], pixel);
      high[axis] = std::max(high[axis], pixel);
    }
  }
  const auto clamp = [](double value, int limit)
  { return static_cast<int>(std::min(std::max(value, 0.0), static_cast<double>(limit))); };
  std::array<int, 4> rect = { clamp(std::floor(low[0]) - margin, w),
    clamp(std::floor(low[1]) - margin, h), clamp(std::ceil(high[0]) + margin, w),
    clamp(std::ceil(high[1]) + margin, h) };
  if (rect[0] >= rect[2] || rect[1] >= rect[3])
  {
    return { 0, 0, 0, 0 };
  }
  return rect;
}

/// The widest line a visible outline actor of the renderer may draw, in pixels (0 if none):
/// its lines and hulls reach that far past its prop's bounds.
int WidestOutlineActor(vtkRenderer* renderer)
{
  double widest = 0.0;
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    auto* outline = vtkToonOutlineActor::SafeDownCast(prop);
    if (outline && outline->GetVisibility())
    {
      widest = std::max(widest, outline->GetWidthMapping()->GetMaximum());
    }
  }
  const double highest = vtkToonOutlineActor::HighestWidth;
  return static_cast<int>(std::ceil(std::min(widest, highest)));
}

const char* StageName(int stage)
{
  static const char* const names[] = { "normals", "edges", "spread", "ink", "copying ink" };
  return names[stage];
}

vtkSmartPointer<vtkTextureObject> MakeTexture(vtkOpenGLRenderWindow* window,
  unsigned int internalFormat,
  unsigned int format,
  int dataType,
  int components,
  int vtkType,
  int w,
  int h)
{
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(window);
  texture->SetFormat(format);
  texture->SetInternalFormat(internalFormat);
  texture->SetDataType(dataType);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->Allocate2D(w, h, components, vtkType);
  return texture;
}
}

struct vtkToonScreenOutlinePass::Internals
{
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkTextureObject> Normals;
  vtkSmartPointer<vtkTextureObject> Seeds;
  vtkSmartPointer<vtkTextureObject> Budgets;
  std::array<std::unique_ptr<vtkOpenGLQuadHelper>, NumberOfStages> Stages;
  vtkNew<vtkMatrix4x4> DCVC;
  // False once a blit of the delegate's picture into the destination has been refused.
  bool CanBlit = true;
  // Whether the stages are built for any projection (TOON_GENERAL_PROJECTION,
  // vtkToonScreenCommon.glsl) or for the form VTK's cameras give.
  bool GeneralProjection = false;

  /// Builds the stages again, for any projection or for the usual form.
  void SetGeneralProjection(bool general)
  {
    if (general != this->GeneralProjection)
    {
      this->GeneralProjection = general;
      for (auto& quad : this->Stages)
      {
        quad.reset();
      }
    }
  }

  void Allocate(vtkOpenGLRenderWindow* window, int w, int h)
  {
    if (!this->Framebuffer)
    {
      this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->Framebuffer->SetContext(window);
      this->Color =
        MakeTexture(window, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, VTK_UNSIGNED_CHAR, w, h);
      this->Depth = vtkSmartPointer<vtkTextureObject>::New();
      this->Depth->SetContext(window);
      this->Depth->SetMinificationFilter(vtkTextureObject::Nearest);
      this->Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
      this->Depth->AllocateDepth(w, h, vtkTextureObject::Fixed32);
      this->Normals = MakeTexture(window, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT, w, h);
      this->Seeds = MakeTexture(window, GL_R32F, GL_RED, GL_FLOAT, 1, VTK_FLOAT, w, h);
      this->Budgets = MakeTexture(window, GL_R32F, GL_RED, GL_FLOAT, 1, VTK_FLOAT, w, h);
    }
    for (vtkTextureObject* texture : { this->Color.Get(),
           this->Depth.Get(),
           this->Normals.Get(),
           this->Seeds.Get(),
           this->Budgets.Get() })
    {
      texture->Resize(w, h);
    }
  }

  /// The stage's program, made current; nullptr (with the reason in `error`) if it does not
  /// build.
  vtkShaderProgram* Ready(vtkOpenGLRenderWindow* window, int stage)
  {
    std::unique_ptr<vtkOpenGLQuadHelper>& quad = this->Stages[stage];
    if (!quad)
    {
      std::string fragment = StageSource(stage);
      vtkShaderProgram::Substitute(fragment, CommonTag,
        (this->GeneralProjection ? "#define TOON_GENERAL_PROJECTION\n" : "") +
          std::string(vtkToonScreenCommon));
      vtkShaderProgram::Substitute(fragment, MappingTag, vtkToonMappingDec);
      vtkShaderProgram::Substitute(
        fragment, InkTag, stage == CopyInkStage ? "#define TOON_COPY_PICTURE" : "");
      quad.reset(new vtkOpenGLQuadHelper(window,
        vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(),
        fragment.c_str(),
        ""));
    }
    else
    {
      window->GetShaderCache()->ReadyShaderProgram(quad->Program);
    }
    return quad->Program && quad->Program->GetCompiled() ? quad->Program : nullptr;
  }

  /// Draws the stage into `target` (a texture of the renderer's size), all of it: the
  /// viewport is set here (StartNonOrtho() leaves it as it is; see Render()).
  /// Draws a stage into a texture, on the pixels of `rect` only (x0, y0, x1, y1); nothing
  /// for an empty one (no prop visible).
  void DrawInto(vtkOpenGLState* state, vtkTextureObject* target, int stage, int w, int h,
    const std::array<int, 4>& rect)
  {
    if (rect[0] >= rect[2] || rect[1] >= rect[3])
    {
      return;
    }
    this->Framebuffer->SaveCurrentBindingsAndBuffers();
    this->Framebuffer->Bind();
    this->Framebuffer->AddColorAttachment(0, target);
    this->Framebuffer->ActivateDrawBuffers(1);
    this->Framebuffer->StartNonOrtho(w, h);
    state->vtkglViewport(0, 0, w, h);
    state->vtkglScissor(rect[0], rect[1], rect[2] - rect[0], rect[3] - rect[1]);
    this->Stages[stage]->Render();
    this->Framebuffer->UnBind();
    this->Framebuffer->RestorePreviousBindingsAndBuffers();
  }

  /// Copies the delegate's colour and depth (the pass's framebuffer, depth still attached)
  /// into the framebuffer bound for drawing, at (x, y); false (and no more tries) where GL
  /// refuses it, as it does for a destination of another depth format or multisampled.
  bool BlitPicture(vtkOpenGLState* state, int x, int y, int w, int h)
  {
    if (!this->CanBlit)
    {
      return false;
    }
    state->PushReadFramebufferBinding();
    this->Framebuffer->Bind(GL_READ_FRAMEBUFFER);
    this->Framebuffer->ActivateReadBuffer(0);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglDepthMask(GL_TRUE);
    while (glGetError() != GL_NO_ERROR)
    {
      // errors left by others are not this blit's
    }
    state->vtkglBlitFramebuffer(
      0, 0, w, h, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    this->CanBlit = glGetError() == GL_NO_ERROR;
    state->PopReadFramebufferBinding();
    return this->CanBlit;
  }

  void Release(vtkWindow* window)
  {
    for (auto& quad : this->Stages)
    {
      if (quad)
      {
        quad->ReleaseGraphicsResources(window);
      }
      quad.reset();
    }
    for (vtkTextureObject* texture : { this->Color.Get(),
           this->Depth.Get(),
           this->Normals.Get(),
           this->Seeds.Get(),
           this->Budgets.Get() })
    {
      if (texture)
      {
        texture->ReleaseGraphicsResources(window);
      }
    }
    if (this->Framebuffer)
    {
      this->Framebuffer->ReleaseGraphicsResources(window);
    }
    this->Framebuffer = nullptr;
    this->CanBlit = true;
    this->Color = this->Depth = this->Normals = this->Seeds = this->Budgets = nullptr;
  }
};

//------------------------------------------------------------------------------
vtkToonScreenOutlinePass::vtkToonScreenOutlinePass()
  : Internal(new Internals)
  , WidthMapping(vtkSmartPointer<vtkToonDistanceMapping>::New())
  , DistanceReference(vtkSmartPointer<vtkToonDistanceReference>::New())
{
  this->WidthMapping->SetK(DefaultWidthK);
  this->WidthMapping->SetRange(DefaultMinimumWidth, DefaultMaximumWidth);
}

//------------------------------------------------------------------------------
vtkToonScreenOutlinePass::~vtkToonScreenOutlinePass() = default;

//------------------------------------------------------------------------------
vtkToonDistanceMapping* vtkToonScreenOutlinePass::GetWidthMapping()
{
  return this->WidthMapping;
}

//------------------------------------------------------------------------------
void vtkToonScreenOutlinePass::SetWidthMapping(vtkToonDistanceMapping* mapping)
{
  if (!mapping)
  {
    vtkErrorMacro("SetWidthMapping: the screen outline needs a mapping; nullptr refused.");
    return;
  }
  if (mapping != this->WidthMapping)
  {
    this->WidthMapping = mapping;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkToonDistanceReference* vtkToonScreenOutlinePass::GetDistanceReference()
{
  return this->DistanceReference;
}

//------------------------------------------------------------------------------
void vtkToonScreenOutlinePass::SetDistanceReference(vtkToonDistanceReference* reference)
{
  if (!reference)
  {
    vtkErrorMacro("SetDistanceReference: the screen outline needs a reference; nullptr refused.");
    return;
  }
  if (reference != this->DistanceReference)
  {
    this->DistanceReference = reference;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkToonScreenOutlinePass::ComputeWidth(double distance) const
{
  return std::min(
    std::max(this->WidthMapping->Evaluate(distance), static_cast<double>(LowestWidth)),
    this->MaximumWidth);
}

//------------------------------------------------------------------------------
void vtkToonScreenOutlinePass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    vtkWarningMacro("Render: no delegate pass; nothing drawn.");
    return;
  }
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("Render: needs an OpenGL render window.");
    return;
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(state);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
  vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);

  // The picture's size and where it goes: the renderer's tile, or all of an outer pass's
  // framebuffer.
  int x = 0;
  int y = 0;
  int w = 0;
  int h = 0;
  if (auto* outer = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer()))
  {
    int size[2];
    outer->GetLastSize(size);
    w = size[0];
    h = size[1];
  }
  else
  {
    renderer->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  }
  if (w <= 0 || h <= 0)
  {
    return;
  }
  Internals& internal = *this->Internal;
  internal.Allocate(window, w, h);

  // 1. The delegate's picture, with its depth.
  internal.Framebuffer->SaveCurrentBindingsAndBuffers();
  internal.Framebuffer->Bind();
  internal.Framebuffer->AddColorAttachment(0, internal.Color);
  internal.Framebuffer->ActivateDrawBuffers(1);
  internal.Framebuffer->AddDepthAttachment(internal.Depth);
  internal.Framebuffer->StartNonOrtho(w, h);
  state->vtkglViewport(0, 0, w, h);
  vtkRenderState inner(renderer);
  inner.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  inner.SetFrameBuffer(internal.Framebuffer);
  inner.SetRequiredKeys(s->GetRequiredKeys());
  this->DelegatePass->Render(&inner);
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
  internal.Framebuffer->UnBind();
  internal.Framebuffer->RestorePreviousBindingsAndBuffers();
  // The picture goes to the destination now, so the ink stage only adds the lines.
  // The inverse projection; the stages are built for its form (vtkToonScreenCommon.glsl).
  vtkCamera* camera = renderer->GetActiveCamera();
  internal.DCVC->DeepCopy(
    camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0));
  internal.DCVC->Invert();
  internal.SetGeneralProjection(!HasUsualProjectionForm(internal.DCVC));

  const bool blitted = internal.BlitPicture(state, x, y, w, h);
  // The stages read the depth texture: it must not stay attached while they draw.
  internal.Framebuffer->RemoveDepthAttachment();

  const double widest = std::min(this->MaximumWidth,
    std::max(static_cast<double>(LowestWidth), this->WidthMapping->GetMaximum()));
  // A seed of width w <= widest inks the pixels (dx, dy) with dx^2 + dy^2 <= (w / 2)^2: none
  // beyond dx^2 + dy^2 = reach, no row or column beyond the radius.
  const int radius = static_cast<int>(std::floor(0.5 * widest));
  const int reach = static_cast<int>(std::floor(0.25 * widest * widest));
  const bool disc = reach <= DiscReach;
  const int inkStage = blitted ? InkStage : CopyInkStage;
  for (int stage : { static_cast<int>(NormalsStage),
         static_cast<int>(EdgesStage),
         disc ? -1 : static_cast<int>(SpreadStage),
         inkStage })
  {
    if (stage >= 0 && !internal.Ready(window, stage))
    {
      vtkErrorMacro(
        "Render: the " << StageName(stage) << " stage's shader does not build; no outline drawn.");
      return;
    }
  }

  // The inverse projection as the stages read it: its diagonal and last column, or all of it,
  // transposed as vtkShaderProgram::SetUniformMatrix() takes it.
  const auto& m = internal.DCVC->Element;
  const float dcvcScale[4] = { static_cast<float>(m[0][0]), static_cast<float>(m[1][1]),
    static_cast<float>(m[2][2]), static_cast<float>(m[3][2]) };
  const float dcvcOffset[4] = { static_cast<float>(m[0][3]), static_cast<float>(m[1][3]),
    static_cast<float>(m[2][3]), static_cast<float>(m[3][3]) };
  internal.DCVC->Transpose();
  const int size[2] = { w, h };
  // Where the stages run (the header says why this margin).
  const std::array<int, 4> rect = this->RestrictToPropBounds
    ? PropRectangle(renderer, w, h, radius + 2 + WidestOutlineActor(renderer))
    : std::array<int, 4>{ 0, 0, w, h };
  this->LastStageArea = static_cast<double>(rect[2] - rect[0]) * (rect[3] - rect[1]) / (w * h);
  auto common = [&](vtkShaderProgram* program)
  {
    internal.Depth->Activate();
    program->SetUniformi("toonDepthTexture", internal.Depth->GetTextureUnit());
    program->SetUniform2i("toonSize", size);
    program->SetUniform2i("toonRectLow", rect.data());
    program->SetUniform2i("toonRectHigh", rect.data() + 2);
    if (internal.GeneralProjection)
    {
      program->SetUniformMatrix("toonDCVCMatrix", internal.DCVC);
    }
    else
    {
      program->SetUniform4f("toonDCVCScale", dcvcScale);
      program->SetUniform4f("toonDCVCOffset", dcvcOffset);
    }
  };

  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  // Every stage sets its scissor box: the rectangle, or for a copying ink stage all of it.
  state->vtkglEnable(GL_SCISSOR_TEST);
  // With no prop visible nothing is searched (DrawInto() draws nothing), and the ink stage
  // only copies (or, after a blit, has nothing to do).
  const bool search = rect[2] > rect[0] && rect[3] > rect[1];

  // 2. Normals.
  common(internal.Ready(window, NormalsStage));
  internal.DrawInto(state, internal.Normals, NormalsStage, w, h, rect);

  // 3. Seeds, with their widths.
  {
    vtkShaderProgram* program = internal.Ready(window, EdgesStage);
    common(program);
    internal.Normals->Activate();
    program->SetUniformi("toonNormalTexture", internal.Normals->GetTextureUnit());
    program->SetUniformf("toonDepthThreshold", static_cast<float>(this->DepthThreshold));
    program->SetUniformf("toonCosFeatureAngle",
      static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(this->FeatureAngle))));
    // Under a parallel projection the camera's distance changes nothing in the picture: the
    // threshold is relative to the distance at which a perspective camera of the same view
    // angle would show it, so a dolly there changes no line either.
    const double parallelDistance = camera->GetParallelProjection() ? camera->GetParallelScale() /
        std::tan(vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle()))
                                                                    : 0.0;
    program->SetUniformf("toonParallelDistance", static_cast<float>(parallelDistance));
    program->SetUniformf(
      "toonUnitLength", static_cast<float>(this->DistanceReference->GetUnitLength(nullptr)));
    vtkToonDistanceMapping* mapping = this->WidthMapping;
    program->SetUniformi("toonMappingMode", mapping->GetMode());
    const float kNearFar[3] = { static_cast<float>(mapping->GetK()),
      static_cast<float>(mapping->GetNearDistance()),
      static_cast<float>(mapping->GetFarDistance()) };
    program->SetUniform3f("toonMappingKNearFar", kNearFar);
    const float range[2] = { static_cast<float>(mapping->GetMinimum()),
      static_cast<float>(mapping->GetMaximum()) };
    program->SetUniform2f("toonMappingRange", range);
    program->SetUniformf("toonMaximumWidth", static_cast<float>(this->MaximumWidth));
    internal.DrawInto(state, internal.Seeds, EdgesStage, w, h, rect);
    internal.Normals->Deactivate();
  }

  // 4. The dilation's rows, for wide lines; narrow ones are inked from a disc of seeds.
  vtkTextureObject* budgets = internal.Seeds;
  if (!disc)
  {
    vtkShaderProgram* program = internal.Ready(window, SpreadStage);
    common(program);
    internal.Seeds->Activate();
    program->SetUniformi("toonSeedTexture", internal.Seeds->GetTextureUnit());
    program->SetUniformi("toonRadius", radius);
    internal.DrawInto(state, internal.Budgets, SpreadStage, w, h, rect);
    internal.Seeds->Deactivate();
    budgets = internal.Budgets;
  }

  // 5. The dilation's columns, or its discs: the lines over the blitted picture, or the
  // picture with its lines and depth where the blit was refused.
  {
    vtkShaderProgram* program = internal.Ready(window, inkStage);
    common(program);
    internal.Color->Activate();
    budgets->Activate();
    program->SetUniformi("toonColorTexture", internal.Color->GetTextureUnit());
    program->SetUniformi("toonBudgetTexture", budgets->GetTextureUnit());
    program->SetUniformi("toonRadius", radius);
    program->SetUniformi("toonDisc", disc ? 1 : 0);
    program->SetUniformi("toonReads", disc ? DiscReads[reach] : 2 * radius + 1);
    const float color[3] = { static_cast<float>(this->OutlineColor[0]),
      static_cast<float>(this->OutlineColor[1]),
      static_cast<float>(this->OutlineColor[2]) };
    program->SetUniform3f("toonOutlineColor", color);
    state->vtkglViewport(x, y, w, h);
    if (blitted)
    {
      state->vtkglScissor(x + rect[0], y + rect[1], rect[2] - rect[0], rect[3] - rect[1]);
    }
    else
    {
      state->vtkglScissor(x, y, w, h);
      state->vtkglEnable(GL_DEPTH_TEST);
      state->vtkglDepthFunc(GL_ALWAYS);
      state->vtkglDepthMask(GL_TRUE);
    }
    if (search || !blitted)
    {
      internal.Stages[inkStage]->Render();
    }
    budgets->Deactivate();
    internal.Color->Deactivate();
  }
  internal.Depth->Deactivate();
  vtkOpenGLCheckErrorMacro("failed after Render");
}

//------------------------------------------------------------------------------
bool vtkToonScreenOutlinePass::GetLastGeneralProjection() const
{
  return this->Internal->GeneralProjection; // set by each Render()
}

//------------------------------------------------------------------------------
void vtkToonScreenOutlinePass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  this->Internal->Release(w);
}

//------------------------------------------------------------------------------
void vtkToonScreenOutlinePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumWidth: " << this->MaximumWidth << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "DepthThreshold: " << this->DepthThreshold << "\n";
  os << indent << "OutlineColor: " << this->OutlineColor[0] << " " << this->OutlineColor[1] << " "
     << this->OutlineColor[2] << "\n";
  os << indent << "WidthMapping:\n";
  this->WidthMapping->PrintSelf(os, indent.GetNextIndent());
  os << indent << "DistanceReference:\n";
  this->DistanceReference->PrintSelf(os, indent.GetNextIndent());
}
