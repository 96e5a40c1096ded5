# Sources of common/classify (explicit list): part code, training archetypes, the 16-5-1 MLP.
target_sources(gbc_common PRIVATE
  part_code.cpp
  training_archetypes.cpp
  training_features.cpp
  handle_classifier.cpp
  part_model.cpp
  mesh_handle.cpp
  tournament_summary.cpp
  workshop_tool_grasp.cpp
)
# OpenCV's ml module (cv::ml::ANN_MLP). Debian's libopencv-ml-dev ships no OpenCVConfig.cmake
# (that comes with libopencv-dev, which pulls VTK), so fall back to the headers and libraries.
find_package(OpenCV QUIET COMPONENTS core ml)
if(OpenCV_FOUND)
  target_include_directories(gbc_common SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(gbc_common PRIVATE opencv_core opencv_ml)
else()
  find_path(GBC_OPENCV_INCLUDE_DIR opencv2/ml.hpp PATH_SUFFIXES opencv4 REQUIRED)
  find_library(GBC_OPENCV_CORE_LIBRARY opencv_core REQUIRED)
  find_library(GBC_OPENCV_ML_LIBRARY opencv_ml REQUIRED)
  target_include_directories(gbc_common SYSTEM PRIVATE ${GBC_OPENCV_INCLUDE_DIR})
  target_link_libraries(gbc_common PRIVATE ${GBC_OPENCV_CORE_LIBRARY} ${GBC_OPENCV_ML_LIBRARY})
endif()
target_link_libraries(gbc_common PRIVATE Threads::Threads)
