# libFuzzer targets, one per reader (ORRERY_BUILD_FUZZERS, the fuzz preset; run: scripts/fuzz.sh).
# A new target is one .cpp defining LLVMFuzzerTestOneInput and one orrery_add_fuzzer() line here:
# scripts/fuzz.sh runs every target of the manifest. Seeds: the committed seeds/<target>/, the
# regression inputs of tests/data/regressions/<reader>/, and the repository's and the course's
# files of that kind (read in place, copied only into the build tree).
set(_regressions "${CMAKE_SOURCE_DIR}/tests/data/regressions")
set(_seeds "${CMAKE_CURRENT_SOURCE_DIR}/seeds")

orrery_add_fuzzer(scene SOURCES fuzz_scene.cpp LIBS orrery::scene
    SEEDS "${_seeds}/scene" "${_regressions}/scene" "${CMAKE_SOURCE_DIR}/scenes"
          "${ORRERY_CONFORMANCE_DIR}/phase1" "${ORRERY_CONFORMANCE_DIR}/phase2"
          "${ORRERY_CONFORMANCE_DIR}/phase3" "${ORRERY_CONFORMANCE_DIR}/phase4"
    PATTERN "*.xml"
    DICT "${CMAKE_CURRENT_SOURCE_DIR}/scene.dict")
orrery_add_fuzzer(3d SOURCES fuzz_model_3d.cpp LIBS orrery::geometry
    SEEDS "${_seeds}/3d" "${_regressions}/3d")
orrery_add_fuzzer(obj SOURCES fuzz_model_obj.cpp LIBS orrery::geometry
    SEEDS "${_seeds}/obj" "${_regressions}/obj"
    DICT "${CMAKE_CURRENT_SOURCE_DIR}/obj.dict")
orrery_add_fuzzer(glb SOURCES fuzz_glb.cpp LIBS orrery::geometry
    SEEDS "${_seeds}/glb" "${_regressions}/glb" "${CMAKE_SOURCE_DIR}/tests/data/models"
    PATTERN "*.glb")
orrery_add_fuzzer(patch SOURCES fuzz_patch.cpp LIBS orrery::geometry
    SEEDS "${_seeds}/patch" "${_regressions}/patch" "${ORRERY_CONFORMANCE_DIR}/patches"
    PATTERN "*.patch")
# Texture decoding needs stage (and so render's libraries); a preset without it has four targets.
if(TARGET orrery::stage)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(FUZZ_STB REQUIRED IMPORTED_TARGET stb)
    orrery_add_fuzzer(image SOURCES fuzz_image.cpp LIBS orrery::stage PkgConfig::FUZZ_STB
        SEEDS "${_seeds}/image" "${_regressions}/image" "${ORRERY_CONFORMANCE_DIR}/phase4")
endif()

orrery_write_fuzz_manifest()
