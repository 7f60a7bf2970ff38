# Overhead camera (paper 003's visual GPS): the emulator (sim/camera) and the marker tracker
# (host/tracker), C++17 over OpenCV 4 (which has no C API), each behind a
# C-style header; everything that uses them stays C. Included by Makefile.
#   build/bin/camera    lockstep participant CAMERA: render + track + publish
#   build/bin/tracker   the tracker on a real camera, a video or image files
#   build/bin/bench-camera, make bench-camera: accuracy and speed benchmark
CXX ?= g++
# OPENCV_CFLAGS and OPENCV_LIBS come from pkg-config via $(CONFIG_MK)
# (Makefile), read only once tools/launch/deps.sh has installed OpenCV.
OPENCV_LINK := -Wl,--as-needed $(OPENCV_LIBS) -lapriltag
CAM_CXXFLAGS := -std=c++17 -O2 -g -Wall -Wextra -Werror -MMD -MP -D_DEFAULT_SOURCE \
                $(filter -I%,$(HOST_CFLAGS)) -Ihost/tracker -Isim/camera $(OPENCV_CFLAGS)
CAM_INC := -Ihost/tracker -Isim/camera

$(BUILD)/obj/%.o: %.cpp $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(CXX) $(CAM_CXXFLAGS) -c $< -o $@

CAMERA_LIBS := $(BUILD)/lib/libcamera.a $(BUILD)/lib/libtracker.a
$(BUILD)/lib/libtracker.a: $(BUILD)/obj/host/tracker/tracker.o $(BUILD)/obj/host/tracker/cam_model.o
$(BUILD)/lib/libcamera.a: $(BUILD)/obj/sim/camera/render.o $(BUILD)/obj/sim/camera/selfcal.o
# the C users of the C-style headers
$(BUILD)/obj/tools/bench/bench_camera.o $(BUILD)/obj/tests/unit/test_tracker.o $(BUILD)/obj/sim/camera/selfcal.o: HOST_CFLAGS += $(CAM_INC)

CAM_LINK = $(CXX) $(filter %.o,$^) $(CAMERA_LIBS) $(HOST_LIBS) $(HOST_LDLIBS) $(OPENCV_LINK)
$(BIN)/camera: $(patsubst %.cpp,$(BUILD)/obj/%.o,sim/camera/main.cpp) $(CAMERA_LIBS) $(HOST_LIBS)
	@mkdir -p $(dir $@)
	$(CAM_LINK) -o $@
$(BIN)/tracker: $(patsubst %.cpp,$(BUILD)/obj/%.o,host/tracker/main.cpp) $(CAMERA_LIBS) $(HOST_LIBS)
	@mkdir -p $(dir $@)
	$(CAM_LINK) -o $@
$(BIN)/bench-camera: $(call OBJ,tools/bench/bench_camera.c) $(CAMERA_LIBS) $(HOST_LIBS)
	@mkdir -p $(dir $@)
	$(CAM_LINK) -o $@
$(BUILD)/test/test_tracker: $(BUILD)/obj/tests/unit/test_tracker.o $(CAMERA_LIBS) $(HOST_LIBS)
	@mkdir -p $(dir $@)
	$(CAM_LINK) -lcmocka -o $@

HOST_BINS += $(BIN)/camera $(BIN)/tracker

.PHONY: bench-camera
bench-camera: $(DEPS_STAMP) $(BIN)/bench-camera ## camera benchmark: tracker accuracy (ours vs paper 003's) and speed
	@taskset -c 0 $(BIN)/bench-camera
