# Golden-image regression tests: every method on scenes/boxes.json at 160 x 120, rendered
# headless and checked with `render --expect` against the PNGs in this folder. The goldens were
# rendered by penumbra itself (`cmake --build build --target update_goldens` rewrites them), so
# these tests catch changes, not errors: accuracy is tested against analytic answers and the
# Embree reference elsewhere (tests/render).
#
# Tolerances (README, "Screenshot tests"): on one build and device the images are
# bit-identical (the reproducibility tests below check it), so the tolerance only has to absorb
# what differs across drivers and CPUs: rounding in the rasterizer, the shading and the sRGB
# encoding, which moves a pixel by one or two 8-bit levels, and the few pixels where a depth
# comparison or a triangle edge falls the other way. A pixel may differ by up to 3 levels
# (--max-diff 0.012), and 0.05% of the pixels (9 of 19200) by more. The light moved so that the
# shadow moves by one light-view texel must fail (the golden_*_light_moved tests): measured
# here, that moves 38 pixels (hard) to 663 (raytrace) by more than 3 levels.
set(GOLDEN_SCENE ${CMAKE_SOURCE_DIR}/scenes/boxes.json)
set(GOLDEN_MOVED_SCENE ${CMAKE_CURRENT_SOURCE_DIR}/boxes_light_moved.json)
set(GOLDEN_TOLERANCE --max-diff 0.012 --max-fraction 0.0005)
set(GOLDEN_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${GOLDEN_OUT})
set(GOLDEN_METHODS none hard pcss lam accum raytrace cbrt)
# Small settings, so that the whole set renders in a few seconds on llvmpipe and 2 cores.
set(GOLDEN_FLAGS_none "")
set(GOLDEN_FLAGS_hard --lam-size 128)
set(GOLDEN_FLAGS_pcss --lam-size 128)
set(GOLDEN_FLAGS_lam --lam-size 128 --light-samples 16)
set(GOLDEN_FLAGS_accum --lam-size 128 --light-samples 16)
set(GOLDEN_FLAGS_raytrace --light-cells 8)
set(GOLDEN_FLAGS_cbrt --light-cells 8)

set(update_commands "")
foreach(method ${GOLDEN_METHODS})
  set(render_args render ${GOLDEN_SCENE} --width 160 --height 120 --method ${method} ${GOLDEN_FLAGS_${method}})
  add_test(NAME golden_${method}
    COMMAND penumbra ${render_args} --out ${GOLDEN_OUT}/${method}.png
      --expect ${CMAKE_CURRENT_SOURCE_DIR}/${method}.png ${GOLDEN_TOLERANCE}
      --diff ${GOLDEN_OUT}/${method}.diff.png --report ${GOLDEN_OUT}/${method}.html)
  set_tests_properties(golden_${method} PROPERTIES LABELS golden)
  list(APPEND update_commands COMMAND penumbra ${render_args} --out ${GOLDEN_OUT}/${method}.png
    --expect ${CMAKE_CURRENT_SOURCE_DIR}/${method}.png --update-expected)
endforeach()
add_custom_target(update_goldens ${update_commands} DEPENDS penumbra
  COMMENT "Rewriting tests/golden/*.png from this build")

# The golden tests can fail: in boxes_light_moved.json the light is 4.8 cm to the side. The
# occluder is halfway between the light (3 m) and the floor, so its shadow on the floor moves
# by 2.4 cm: one texel of a 128^2 light view there (2.38 cm). Every method that casts a shadow
# must then exit 3 (not 2) with the same tolerances (`none` casts no shadow: not tested).
foreach(method hard pcss lam accum raytrace cbrt)
  add_test(NAME golden_${method}_light_moved
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh 3 $<TARGET_FILE:penumbra>
      render ${GOLDEN_MOVED_SCENE} --width 160 --height 120 --method ${method} ${GOLDEN_FLAGS_${method}}
      --out ${GOLDEN_OUT}/${method}_light_moved.png --expect ${CMAKE_CURRENT_SOURCE_DIR}/${method}.png
      ${GOLDEN_TOLERANCE})
  set_tests_properties(golden_${method}_light_moved PROPERTIES LABELS golden)
endforeach()

# Reproducibility: every method, two runs at 1 and two at 2 threads, bit-identical EXRs.
foreach(method ${GOLDEN_METHODS})
  set(channels R,G,B,A)
  if(method STREQUAL raytrace OR method STREQUAL cbrt)
    set(channels R,G,B,A,Y,rays)
  endif()
  add_test(NAME reproducible_${method}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/reproducible.sh $<TARGET_FILE:penumbra> ${GOLDEN_OUT}/reproducible
      ${method} ${channels} ${GOLDEN_SCENE} --width 160 --height 120 --method ${method} ${GOLDEN_FLAGS_${method}})
  set_tests_properties(reproducible_${method} PROPERTIES LABELS golden)
endforeach()

# The previewer's window shows the same pixels as the headless render (tone mapping, exposure,
# coverage): its screenshot and `render`'s PNG, bit-identical. `hard`: the LAM's progressive
# precompute in the window takes a load-dependent number of frames to converge.
add_test(NAME golden_window_matches_render
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/window_matches_render.sh $<TARGET_FILE:penumbra> ${GOLDEN_OUT}/window
    ${GOLDEN_SCENE} --method hard ${GOLDEN_FLAGS_hard})
set_tests_properties(golden_window_matches_render PROPERTIES LABELS "golden;ui" SKIP_RETURN_CODE 77)
