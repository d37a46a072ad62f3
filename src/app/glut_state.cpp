// glutGet, glutDeviceGet, glutLayerGet and glutSetOption (fg_state.c): GLUT's enum values,
// answered from the window list, the display modes and the backend.
#include "vc/app/glut.hpp"

namespace vc::app {

namespace {

// The numbers of GL/glut.h and GL/freeglut.h.
enum : int {
  kWindowX = 0x64,
  kWindowY,
  kWindowWidth,
  kWindowHeight,
  kWindowBufferSize,
  kWindowStencilSize,
  kWindowDepthSize,
  kWindowRedSize,
  kWindowGreenSize,
  kWindowBlueSize,
  kWindowAlphaSize,
  kWindowAccumRedSize,
  kWindowAccumGreenSize,
  kWindowAccumBlueSize,
  kWindowAccumAlphaSize,
  kWindowDoublebuffer,
  kWindowRgba,
  kWindowParent,
  kWindowNumChildren,
  kWindowColormapSize,
  kWindowNumSamples,
  kWindowStereo,
  kWindowCursor,
  kWindowFormatId,
  kInitState,
  kWindowSrgb,
  kScreenWidth = 0xC8,
  kScreenHeight,
  kScreenWidthMm,
  kScreenHeightMm,
  kMenuNumItems = 0x12C,
  kDisplayModePossible = 0x190,
  kInitWindowX = 0x1F4,
  kInitWindowY,
  kInitWindowWidth,
  kInitWindowHeight,
  kInitDisplayMode,
  kActionOnWindowClose,
  kWindowBorderWidth,
  kWindowHeaderHeight,
  kVersion,
  kRenderingContext,
  kDirectRendering,
  kFullScreen,
  kInitMajorVersion = 0x200,
  kInitMinorVersion,
  kInitFlags,
  kInitProfile,
  kSkipStaleMotionEvents,
  kGeometryVisualizeNormals,
  kStrokeFontDrawJoinDots,
  kAllowNegativeWindowPosition,
  kElapsedTime = 0x2BC,
  kHasKeyboard = 0x258,
  kHasMouse,
  kHasSpaceball,
  kHasDialAndButtonBox,
  kHasTablet,
  kNumMouseButtons,
  kNumSpaceballButtons,
  kNumButtonBoxButtons,
  kNumDials,
  kNumTabletButtons,
  kDeviceIgnoreKeyRepeat,
  kDeviceKeyRepeat,
  kHasJoystick,
  kOwnsJoystick,
  kJoystickButtons,
  kJoystickAxes,
  kJoystickPollRate,
  kOverlayPossible = 0x320,
  kLayerInUse,
  kHasOverlay,
  kTransparentIndex,
  kNormalDamaged,
  kOverlayDamaged,
};

int bits_of(unsigned m, unsigned bit, int n) {
  return (m & bit) ? n : 0;
}

}  // namespace

int Glut::get(int what) {
  // GLUT_ELAPSED_TIME and GLUT_INIT_STATE answer before glutInit (freeglut).
  if (what == kElapsedTime) return int(elapsed_ms());
  if (what == kInitState) return initialised_;
  require_init("glutGet");
  switch (what) {
    case kScreenWidth:
      return backend_->screen_width();
    case kScreenHeight:
      return backend_->screen_height();
    case kScreenWidthMm:
      return backend_->screen_width_mm();
    case kScreenHeightMm:
      return backend_->screen_height_mm();
    case kInitWindowX:
      return init_x_;
    case kInitWindowY:
      return init_y_;
    case kInitWindowWidth:
      return init_w_;
    case kInitWindowHeight:
      return init_h_;
    case kInitDisplayMode:
      return int(init_mode_);
    case kDisplayModePossible:
      // RGBA with any of double, depth, stencil, alpha, accumulation; no index, stereo or
      // luminance visuals.
      return (init_mode_ & (mode::kIndex | mode::kStereo | mode::kLuminance)) == 0;
    case kActionOnWindowClose:
      return action_on_close_;
    case kVersion:
      return 30400;  // the freeglut version whose behaviour this follows (3.4.0)
    case kRenderingContext:
      return 0;  // GLUT_CREATE_NEW_CONTEXT
    case kDirectRendering:
      return 1;
    case kInitMajorVersion:
      return 1;
    case kInitMinorVersion:
      return 3;
    case kInitFlags:
    case kInitProfile:
      return 0;
    case kSkipStaleMotionEvents:
    case kGeometryVisualizeNormals:
    case kStrokeFontDrawJoinDots:
      return 0;
    case kAllowNegativeWindowPosition:
      return 0;
    case kMenuNumItems: {
      Menu* m = menu(current_menu_);
      return m ? int(m->entries.size()) : 0;
    }
    default:
      break;
  }
  const Window* w = window(current_window_);
  if (!w) return what >= kWindowX && what <= kWindowSrgb ? 0 : -1;
  const unsigned m = w->display_mode;
  switch (what) {
    case kWindowX:
    case kWindowY: {
      // Top-level windows: on the screen; subwindows: in their parent.
      return what == kWindowX ? w->x : w->y;
    }
    case kWindowWidth:
      return w->width;
    case kWindowHeight:
      return w->height;
    case kWindowBufferSize:
      return 24 + bits_of(m, mode::kAlpha, 8);
    case kWindowStencilSize:
      return bits_of(m, mode::kStencil, 8);
    case kWindowDepthSize:
      return bits_of(m, mode::kDepth, 24);
    case kWindowRedSize:
    case kWindowGreenSize:
    case kWindowBlueSize:
      return 8;
    case kWindowAlphaSize:
      return bits_of(m, mode::kAlpha, 8);
    case kWindowAccumRedSize:
    case kWindowAccumGreenSize:
    case kWindowAccumBlueSize:
    case kWindowAccumAlphaSize:
      return 0;  // no accumulation buffer in this version
    case kWindowDoublebuffer:
      return (m & mode::kDouble) != 0;
    case kWindowRgba:
      return 1;
    case kWindowParent:
      return w->parent;
    case kWindowNumChildren:
      return int(w->children.size());
    case kWindowColormapSize:
      return 0;
    case kWindowNumSamples:
      return 0;
    case kWindowStereo:
      return 0;
    case kWindowCursor:
      return w->cursor;
    case kWindowFormatId:
      return 1;
    case kWindowSrgb:
      return 0;
    case kWindowBorderWidth:
    case kWindowHeaderHeight:
      return 0;  // viscomp's windows have no decorations of their own
    case kFullScreen:
      return w->fullscreen;
    default:
      warning("glutGet(): missing enum handle " + std::to_string(what));
      return -1;
  }
}

int Glut::device_get(int what) {
  require_init("glutDeviceGet");
  switch (what) {
    case kHasKeyboard:
    case kHasMouse:
      return 1;
    case kNumMouseButtons:
      return 3;
    case kHasSpaceball:
    case kHasDialAndButtonBox:
    case kHasTablet:
    case kNumSpaceballButtons:
    case kNumButtonBoxButtons:
    case kNumDials:
    case kNumTabletButtons:
    case kHasJoystick:
    case kOwnsJoystick:
    case kJoystickButtons:
    case kJoystickAxes:
    case kJoystickPollRate:
      return 0;
    case kDeviceIgnoreKeyRepeat:
      return ignore_key_repeat_;
    case kDeviceKeyRepeat:
      return key_repeat_;
    default:
      warning("glutDeviceGet(): missing enum handle " + std::to_string(what));
      return -1;
  }
}

int Glut::layer_get(int what) {
  require_init("glutLayerGet");
  switch (what) {
    case kOverlayPossible:
    case kHasOverlay:
      return 0;
    case kLayerInUse:
      return 0;  // GLUT_NORMAL
    case kTransparentIndex:
      return -1;
    case kNormalDamaged:
      return 0;
    case kOverlayDamaged:
      return -1;
    default:
      warning("glutLayerGet(): missing enum handle " + std::to_string(what));
      return -1;
  }
}

void Glut::set_option(int what, int value) {
  switch (what) {
    case kInitWindowX:
      init_x_ = value;
      break;
    case kInitWindowY:
      init_y_ = value;
      break;
    case kInitWindowWidth:
      if (value > 0) init_w_ = value;
      break;
    case kInitWindowHeight:
      if (value > 0) init_h_ = value;
      break;
    case kInitDisplayMode:
      init_mode_ = unsigned(value);
      break;
    case kActionOnWindowClose:
      if (value >= kActionExit && value <= kActionContinueExecution) action_on_close_ = value;
      break;
    case kRenderingContext:
    case kDirectRendering:
    case kInitMajorVersion:
    case kInitMinorVersion:
    case kInitFlags:
    case kInitProfile:
    case kSkipStaleMotionEvents:
    case kGeometryVisualizeNormals:
    case kStrokeFontDrawJoinDots:
    case kAllowNegativeWindowPosition:
      break;  // accepted: one kind of context, drawn in-process
    case kWindowCursor:
      if (window(current_window_)) set_cursor(value);
      break;
    default:
      warning("glutSetOption(): missing enum handle " + std::to_string(what));
      break;
  }
}

}  // namespace vc::app
