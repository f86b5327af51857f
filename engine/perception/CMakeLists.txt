# What the robot believes it sees: the oracle (truth through an error model) and
# the stereo pipeline on the eye images. This is the only layer that includes
# OpenCV; its public headers (perception.h, oracle_perception.h, stereo_pipeline.h,
# stereo_params.h, eye_calibration.h) show no OpenCV type, so the layers above
# never see it.
periskin_add_layer(perception
  SOURCES
    colour_tracker.cpp
    cv_bridge.cpp
    eye_calibration.cpp
    independent_motion.cpp
    object_filter.cpp
    oracle_perception.cpp
    stereo_perception.cpp
    stereo_pipeline.cpp
    stereo_triangulation.cpp
  DEPS core
  PRIVATE_LIBS opencv_core opencv_imgproc opencv_calib3d opencv_video)
# OpenCV's headers are this layer's alone (PRIVATE): a layer above that tried to include
# one would not find it. The layer's own tests add them to test the internal stages.
target_include_directories(periskin_perception SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
