# Sources of common/viz (explicit list): PNG renders of grasps for people (OpenCV imgproc and
# imgcodecs; Debian's -dev packages ship no OpenCVConfig.cmake without libopencv-dev, see classify/).
target_sources(gbc_common PRIVATE
  render_grasp.cpp
)
find_path(GBC_OPENCV_IMGPROC_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(GBC_OPENCV_IMGPROC_LIBRARY opencv_imgproc REQUIRED)
find_library(GBC_OPENCV_IMGCODECS_LIBRARY opencv_imgcodecs REQUIRED)
target_include_directories(gbc_common SYSTEM PRIVATE ${GBC_OPENCV_IMGPROC_INCLUDE_DIR})
target_link_libraries(gbc_common PRIVATE ${GBC_OPENCV_IMGPROC_LIBRARY} ${GBC_OPENCV_IMGCODECS_LIBRARY})
