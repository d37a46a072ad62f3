// vc::app::Glut headless: the main loop's order, redisplay coalescing, the virtual clock and
// timers, idle, every scripted event kind, multiple windows and subwindows, leaving the loop,
// menus with submenus and GLUT's current-menu rules, glutGet, and freeglut's misuse messages.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "vc/app/glut.hpp"
#include "vc/io/image_io.hpp"

namespace vc::app {
namespace {

struct Exited {
  int status;
};
struct Fatal {
  std::string message;
};

// A headless Glut whose exits and fatal errors throw, with VC_GLUT_* from the test.
class GlutTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* v :
         {"VC_GLUT_EVENTS", "VC_GLUT_CAPTURE", "VC_GLUT_FRAMES", "VC_GLUT_FRAME_MS"})
      unsetenv(v);
    dir_ = std::filesystem::temp_directory_path() /
           ("vc_glut_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    g_.set_backend(make_headless_backend());
    g_.set_exit_handler([](int s) { throw Exited{s}; });
    g_.set_error_handler([](const std::string& m) { throw Fatal{m}; });
    g_.set_warning_handler([this](const std::string& m) { warnings_.push_back(m); });
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string script(const std::string& text) {
    const std::string p = (dir_ / "events.txt").string();
    std::ofstream(p) << text;
    setenv("VC_GLUT_EVENTS", p.c_str(), 1);
    return p;
  }
  void init() {
    int argc = 1;
    char name[] = "glut_test";
    char* argv[] = {name, nullptr};
    g_.init(&argc, argv);
  }
  int run() {
    try {
      g_.main_loop();
    } catch (const Exited& e) {
      return e.status;
    }
    return -1;
  }
  Glut g_;
  std::filesystem::path dir_;
  std::vector<std::string> warnings_;
  std::vector<std::string> log_;
};

TEST_F(GlutTest, FirstFrameIsReshapeThenDisplayThenExitAfterEmptyScript) {
  script("# nothing\n\n");
  init();
  g_.init_window_size(64, 48);
  g_.create_window("w");
  g_.display_func([&] { log_.push_back("display " + std::to_string(g_.elapsed_ms())); });
  g_.callbacks("t").reshape = [&](int w, int h) {
    log_.push_back("reshape " + std::to_string(w) + "x" + std::to_string(h));
  };
  EXPECT_EQ(run(), 0);
  EXPECT_EQ(log_, (std::vector<std::string>{"reshape 64x48", "display 0"}));
  EXPECT_EQ(g_.frames_presented(), 1);  // single-buffered: presented when display returned
}

TEST_F(GlutTest, RedisplaysCoalesceAndEachEventIsFollowedByItsRedisplay) {
  script("key a\nkey b\nspecial F3\n");
  init();
  g_.init_display_mode(mode::kDouble);
  g_.create_window("w");
  int displays = 0;
  g_.display_func([&] {
    ++displays;
    g_.swap_buffers();
  });
  g_.callbacks("t").keyboard = [&](unsigned char k, int, int) {
    log_.push_back(std::string("key ") + char(k));
    g_.post_redisplay();
    g_.post_redisplay();  // coalesced with the one before
  };
  g_.callbacks("t").keyboard_up = [&](unsigned char k, int, int) {
    log_.push_back(std::string("up ") + char(k));
    g_.post_redisplay();
  };
  g_.callbacks("t").special = [&](int k, int, int) {
    log_.push_back("special " + std::to_string(k));
  };
  EXPECT_EQ(run(), 0);
  EXPECT_EQ(log_, (std::vector<std::string>{"key a", "up a", "key b", "up b", "special 3"}));
  EXPECT_EQ(displays, 3);  // the first frame and one per key; the special key posted none
  EXPECT_EQ(g_.frames_presented(), 3);
}

TEST_F(GlutTest, VirtualClockAdvancesPerFrameAndTimersFireOnIt) {
  setenv("VC_GLUT_FRAME_MS", "10", 1);
  script("frames 5\n");
  init();
  g_.init_display_mode(mode::kDouble);
  g_.create_window("w");
  std::vector<long long> shown;
  g_.display_func([&] {
    shown.push_back(g_.elapsed_ms());
    g_.swap_buffers();
  });
  std::function<void(int)> tick = [&](int v) {
    log_.push_back("timer " + std::to_string(v) + " at " + std::to_string(g_.elapsed_ms()));
    g_.post_redisplay();
    if (v < 3) g_.timer_func(25, tick, v + 1);
  };
  g_.timer_func(25, tick, 1);
  g_.timer_func(
      0, [&](int) { log_.push_back("zero at " + std::to_string(g_.elapsed_ms())); }, 0);
  EXPECT_EQ(run(), 0);
  // Frame 0 at t = 0; the 0 ms timer fires in the first animation frame (t = 10); nothing is
  // due until 25, so the clock jumps there, and so on.
  EXPECT_EQ(log_, (std::vector<std::string>{"zero at 10", "timer 1 at 25", "timer 2 at 50",
                                            "timer 3 at 75"}));
  EXPECT_EQ(shown, (std::vector<long long>{0, 25, 50, 75}));
}

TEST_F(GlutTest, IdleAnimatesOneFrameEachAndFramesLimitEndsTheRun) {
  setenv("VC_GLUT_FRAMES", "4", 1);
  init();
  g_.init_display_mode(mode::kDouble);
  g_.create_window("w");
  int idles = 0;
  g_.display_func([&] {
    log_.push_back("display " + std::to_string(g_.elapsed_ms()));
    g_.swap_buffers();
  });
  g_.idle_func([&] {
    ++idles;
    g_.post_redisplay();
  });
  EXPECT_EQ(run(), 0);
  EXPECT_EQ(log_,
            (std::vector<std::string>{"display 0", "display 16", "display 32", "display 48"}));
  EXPECT_EQ(idles, 3);
}

TEST_F(GlutTest, MouseMotionWheelAndModifiers) {
  script(
      "passive 5 6\nmouse left down 10 11\nmotion 12 13\nmouse left up 12 13\nwheel UP 1 2\n"
      "key A\nkey \x01\n");
  init();
  g_.create_window("w");
  g_.display_func([] {});
  auto& cb = g_.callbacks("t");
  cb.passive = [&](int x, int y) {
    log_.push_back("passive " + std::to_string(x) + "," + std::to_string(y));
  };
  cb.motion = [&](int x, int y) {
    log_.push_back("motion " + std::to_string(x) + "," + std::to_string(y));
  };
  cb.mouse = [&](int b, int s, int x, int y) {
    log_.push_back("mouse " + std::to_string(b) + " " + std::to_string(s) + " " +
                   std::to_string(x) + "," + std::to_string(y));
  };
  cb.keyboard = [&](unsigned char k, int, int) {
    log_.push_back("key " + std::to_string(k) + " mods " + std::to_string(g_.get_modifiers()));
  };
  EXPECT_EQ(run(), 0);
  // No wheel callback: freeglut reports the step as button 3 down and up.
  EXPECT_EQ(log_, (std::vector<std::string>{"passive 5,6", "mouse 0 0 10,11", "motion 12,13",
                                            "mouse 0 1 12,13", "mouse 3 0 1,2", "mouse 3 1 1,2",
                                            "key 65 mods 1", "key 1 mods 2"}));
}

TEST_F(GlutTest, WheelCallbackAndReshapeEvent) {
  script("wheel DOWN 3 4\nreshape 40 30\n");
  init();
  g_.create_window("w");
  g_.display_func([&] { log_.push_back("display"); });
  g_.callbacks("t").wheel = [&](int w, int d, int x, int y) {
    log_.push_back("wheel " + std::to_string(w) + " " + std::to_string(d) + " " +
                   std::to_string(x) + "," + std::to_string(y));
  };
  g_.callbacks("t").reshape = [&](int w, int h) {
    log_.push_back("reshape " + std::to_string(w) + "x" + std::to_string(h));
  };
  EXPECT_EQ(run(), 0);
  EXPECT_EQ(log_, (std::vector<std::string>{"reshape 300x300", "display", "wheel 0 -1 3,4",
                                            "reshape 40x30", "display"}));
}

TEST_F(GlutTest, MenusWithSubmenusAndTheCurrentMenuRules) {
  script("menu right 2 2\nmenu right 1\nmenu left 1\n");
  init();
  const int win = g_.create_window("w");
  g_.display_func([] {});
  const int sub = g_.create_menu([&](int v) {
    log_.push_back("sub " + std::to_string(v) + " menu " + std::to_string(g_.get_menu()) +
                   " window " + std::to_string(g_.get_window()));
  });
  g_.add_menu_entry("x", 21);
  g_.add_menu_entry("y", 22);
  const int top = g_.create_menu([&](int v) {
    log_.push_back("top " + std::to_string(v) + " menu " + std::to_string(g_.get_menu()));
  });
  g_.add_menu_entry("one", 1);
  g_.add_sub_menu("more", sub);
  g_.attach_menu(kRightButton);
  g_.menu_status_func([&](int s, int, int) { log_.push_back("status " + std::to_string(s)); });
  EXPECT_EQ(g_.get_menu(), top);
  g_.set_menu(sub);
  EXPECT_EQ(g_.get(0x12C), 2);  // GLUT_MENU_NUM_ITEMS of the current menu
  g_.set_menu(top);
  // The last line chooses from the left button, which has no menu: exit 2 naming line 3.
  EXPECT_EQ(run(), 2);
  EXPECT_EQ(log_,
            (std::vector<std::string>{
                "status 1", "sub 22 menu " + std::to_string(sub) + " window " + std::to_string(win),
                "status 0", "status 1", "top 1 menu " + std::to_string(top), "status 0"}));
  EXPECT_EQ(g_.get_menu(), top);  // restored after each callback
  ASSERT_FALSE(warnings_.empty());
  EXPECT_NE(warnings_.back().find("events.txt:3:"), std::string::npos) << warnings_.back();
}

TEST_F(GlutTest, MenuChosenWithTheMouseIsDrawnAndCallsItsEntry) {
  // Press opens at (10, 10); drag to the second entry (Helvetica 18: 23-pixel rows) and release.
  setenv("VC_GLUT_CAPTURE", (dir_ / "f%d.png").c_str(), 1);
  script("mouse right down 10 10\nmotion 20 40\nmouse right up 20 40\n");
  init();
  g_.init_window_size(120, 90);
  g_.create_window("w");
  g_.display_func([] {});
  g_.create_menu([&](int v) { log_.push_back("chose " + std::to_string(v)); });
  g_.add_menu_entry("first", 1);
  g_.add_menu_entry("second", 2);
  g_.attach_menu(kRightButton);
  bool mouse_called = false;
  g_.callbacks("t").mouse = [&](int, int, int, int) { mouse_called = true; };
  EXPECT_EQ(run(), 0);
  EXPECT_EQ(log_, (std::vector<std::string>{"chose 2"}));
  EXPECT_FALSE(mouse_called);  // the button with a menu does not reach the mouse callback
  // Frames: the first, the open menu, the highlight, the picture without the menu.
  EXPECT_EQ(g_.frames_presented(), 4);
  const AnyImage open = io::read_image((dir_ / "f1.png").string());
  const AnyImage closed = io::read_image((dir_ / "f3.png").string());
  const auto& o = open.get<u8>();
  const auto& c = closed.get<u8>();
  // The menu's grey face at its corner, and nothing there once it is gone.
  EXPECT_EQ(o.at(14, 14, 0), 179);
  EXPECT_EQ(c.at(14, 14, 0), 0);
}

TEST_F(GlutTest, MultipleWindowsAndSubwindowsAreDrawnAndComposed) {
  setenv("VC_GLUT_CAPTURE", (dir_ / "f%d.ppm").c_str(), 1);
  script("window 3\nkey k\n");
  init();
  g_.init_window_size(40, 30);
  const int a = g_.create_window("a");
  g_.display_func([&] { log_.push_back("display a"); });
  const int sub = g_.create_subwindow(a, 10, 5, 8, 6);
  g_.display_func([&] {
    log_.push_back("display sub " + std::to_string(g_.get_window()));
    g_.gl().clear_colour(1, 0, 0, 1);
    g_.gl().clear(true, true);
  });
  const int b = g_.create_window("b");
  g_.display_func([&] { log_.push_back("display b"); });
  g_.callbacks("t").keyboard = [&](unsigned char, int, int) {
    log_.push_back("key in " + std::to_string(g_.get_window()));
    g_.post_window_redisplay(sub);
  };
  EXPECT_EQ(a, 1);
  EXPECT_EQ(sub, 2);
  EXPECT_EQ(b, 3);
  g_.set_window(sub);
  EXPECT_EQ(g_.get(0x75), a);  // GLUT_WINDOW_PARENT
  g_.set_window(a);
  EXPECT_EQ(g_.get(0x76), 1);  // GLUT_WINDOW_NUM_CHILDREN
  EXPECT_EQ(run(), 0);
  EXPECT_EQ(log_, (std::vector<std::string>{"display a", "display sub 2", "display b", "key in 3",
                                            "display sub 2"}));
  // Frame 1 is the subwindow's first picture composed into window a at (10, 5).
  const AnyImage f1 = io::read_image((dir_ / "f1.ppm").string());
  EXPECT_EQ(f1.get<u8>().at(10, 5, 0), 255);
  EXPECT_EQ(f1.get<u8>().at(9, 5, 0), 0);
  EXPECT_EQ(f1.get<u8>().at(17, 10, 0), 255);
  EXPECT_EQ(f1.get<u8>().at(18, 10, 0), 0);
}

TEST_F(GlutTest, LeaveMainLoopReturnsWhenAskedAndCloseCallbacksRun) {
  script("key q\nkey never\n");
  EXPECT_THROW(init(), Exited);  // "key never": not one character, exit 2 before any frame
  unsetenv("VC_GLUT_EVENTS");
  Glut g;
  g.set_backend(make_headless_backend());
  g.set_exit_handler([](int s) { throw Exited{s}; });
  std::string events = (dir_ / "e2.txt").string();
  std::ofstream(events) << "key q\nkey z\n";
  setenv("VC_GLUT_EVENTS", events.c_str(), 1);
  int argc = 0;
  g.init(&argc, nullptr);
  g.set_option(0x1F9, kActionMainLoopReturns);  // GLUT_ACTION_ON_WINDOW_CLOSE
  g.create_window("w");
  g.display_func([] {});
  g.callbacks("t").keyboard = [&](unsigned char k, int, int) {
    log_.push_back(std::string("key ") + char(k));
    if (k == 'q') g.leave_main_loop();
  };
  g.callbacks("t").close = [&] { log_.push_back("close"); };
  g.main_loop();  // returns
  EXPECT_EQ(log_, (std::vector<std::string>{"key q", "close"}));
  EXPECT_FALSE(g.initialised());  // freeglut ends the session; glutInit may run again
}

TEST_F(GlutTest, BadScriptsNameTheLine) {
  const auto message = [&](const std::string& text) {
    script(text);
    Glut g;
    g.set_backend(make_headless_backend());
    std::string said;
    int status = -1;
    g.set_warning_handler([&](const std::string& m) { said = m; });
    g.set_exit_handler([&](int s) {
      status = s;
      throw Exited{s};
    });
    int argc = 0;
    try {
      g.init(&argc, nullptr);
      g.create_window("w");
      g.display_func([] {});
      g.main_loop();
    } catch (const Exited&) {
    }
    return std::to_string(status) + " " + said;
  };
  const std::string p = (dir_ / "events.txt").string();
  EXPECT_EQ(message("key a\njump 1 2\n"),
            "2 VC_GLUT_EVENTS: " + p +
                ":2: unknown event 'jump' (key, special, mouse, motion, "
                "passive, wheel, menu, reshape, frames, window)");
  EXPECT_EQ(message("mouse left down 1\n"),
            "2 VC_GLUT_EVENTS: " + p + ":1: expected 'mouse left|middle|right down|up X Y'");
  EXPECT_EQ(message("special F13\n").substr(0, 40 + p.size()),
            ("2 VC_GLUT_EVENTS: " + p + ":1: unknown special key 'F13'").substr(0, 40 + p.size()));
  EXPECT_EQ(message("\n\nmotion -1 0\n"),
            "2 VC_GLUT_EVENTS: " + p + ":3: x -1 is out of range [0, 16383]");
  // Within the format's range but outside the 300 x 300 window: found when delivered.
  EXPECT_EQ(message("key a\npassive 300 5\n"),
            "2 VC_GLUT_EVENTS: " + p + ":2: (300, 5) is outside window 1 of 300 x 300");
  EXPECT_EQ(message("frames x\n"),
            "2 VC_GLUT_EVENTS: " + p + ":1: frame count 'x' is not an integer");
}

TEST_F(GlutTest, MisuseGivesFreeglutsMessages) {
  Glut g;
  g.set_error_handler([](const std::string& m) { throw Fatal{m}; });
  try {
    g.create_window("w");
    FAIL();
  } catch (const Fatal& f) {
    EXPECT_EQ(f.message,
              " ERROR:  Function <glutCreateWindow> called without first calling 'glutInit'.");
  }
  EXPECT_EQ(g.get(0x2BC), 0);  // GLUT_ELAPSED_TIME answers before glutInit
  init();
  try {
    g_.post_redisplay();
    FAIL();
  } catch (const Fatal& f) {
    EXPECT_EQ(f.message,
              " ERROR:  Function <glutPostRedisplay> called with no current window defined.");
  }
  try {
    g_.create_window("w");
    g_.main_loop();
    FAIL();
  } catch (const Fatal& f) {
    EXPECT_EQ(f.message, "ERROR:  No display callback registered for window 1");
  }
  g_.set_window(7);
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_EQ(warnings_[0], "glutSetWindow(): window ID 7 not found!");
}

TEST_F(GlutTest, GetAnswersFromTheWindowAndTheModes) {
  init();
  g_.init_window_position(20, 30);
  g_.init_window_size(64, 32);
  g_.init_display_mode(mode::kDouble | mode::kDepth | mode::kStencil);
  g_.create_window("w");
  EXPECT_EQ(g_.get(0x64), 20);    // GLUT_WINDOW_X
  EXPECT_EQ(g_.get(0x65), 30);    // GLUT_WINDOW_Y
  EXPECT_EQ(g_.get(0x66), 64);    // GLUT_WINDOW_WIDTH
  EXPECT_EQ(g_.get(0x67), 32);    // GLUT_WINDOW_HEIGHT
  EXPECT_EQ(g_.get(0x73), 1);     // GLUT_WINDOW_DOUBLEBUFFER
  EXPECT_EQ(g_.get(0x6A), 24);    // GLUT_WINDOW_DEPTH_SIZE
  EXPECT_EQ(g_.get(0x69), 8);     // GLUT_WINDOW_STENCIL_SIZE
  EXPECT_EQ(g_.get(0xC8), 1280);  // GLUT_SCREEN_WIDTH
  EXPECT_EQ(g_.get(0x1F8), int(mode::kDouble | mode::kDepth | mode::kStencil));
  EXPECT_EQ(g_.device_get(0x25D), 3);  // GLUT_NUM_MOUSE_BUTTONS
  g_.full_screen();
  g_.display_func([] {});
  EXPECT_EQ(g_.get(0x1FF), 1);  // GLUT_FULL_SCREEN
  g_.init_display_string("rgba double depth>=16 samples=0 stencil");
  EXPECT_EQ(g_.init_display_mode(), mode::kDouble | mode::kDepth | mode::kStencil);
}

TEST(CapturePath, ReplacesTheFrameNumber) {
  EXPECT_EQ(capture_path("f%d.png", 7), "f7.png");
  EXPECT_EQ(capture_path("frame-%03d.png", 7), "frame-007.png");
  EXPECT_EQ(capture_path("a%%b%d", 12), "a%b12");
  EXPECT_EQ(capture_path("plain.png", 3), "plain.png");
}

TEST(EventsFile, ParsesEveryKind) {
  const auto e = parse_events(
      "key x\nkey SPACE\nspecial PAGE_DOWN\nspecial F12\nmouse middle up 3 4\nmotion 1 2\n"
      "passive 5 6\nwheel UP 7 8\nmenu right 2 1 3\nreshape 640 480\nframes 10\nwindow 2\n"
      "  # indented comment\r\n",
      "t");
  ASSERT_EQ(e.size(), 12u);
  EXPECT_EQ(e[0].key, 'x');
  EXPECT_EQ(e[1].key, ' ');
  EXPECT_EQ(e[2].key, key::kPageDown);
  EXPECT_EQ(e[3].key, 12);
  EXPECT_EQ(e[4].button, kMiddleButton);
  EXPECT_EQ(e[4].state, kUp);
  EXPECT_EQ(e[6].kind, ScriptEvent::Kind::Passive);
  EXPECT_EQ(e[7].direction, 1);
  EXPECT_EQ(e[8].path, (std::vector<int>{2, 1, 3}));
  EXPECT_EQ(e[9].width, 640);
  EXPECT_EQ(e[10].count, 10);
  EXPECT_EQ(e[11].line, 12);
}

}  // namespace
}  // namespace vc::app
