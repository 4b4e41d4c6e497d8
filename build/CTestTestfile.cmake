# CMake generated Testfile for 
# Source directory: /work/main
# Build directory: /work/main/build
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
subdirs("third_party")
subdirs("src/core")
subdirs("src/scene")
subdirs("src/shadow")
subdirs("src/raytrace")
subdirs("src/gpu")
subdirs("src/platform")
subdirs("src/render")
subdirs("src/ui")
subdirs("src/app")
subdirs("tests")
