# Tests of the programs' own logic: cameras and reload (apps/engine), the demo's generated assets
# (apps/demo-assets). The window test (label window) and the demo's golden image are added below
# when the engine has its window and render modes.
set(_app_sources main.cpp)
set(_app_libs "")
if(TARGET orrery_engine_interactive)
    list(APPEND _app_sources test_camera.cpp test_reloadable.cpp)
    list(APPEND _app_libs orrery_engine_interactive)
endif()
if(TARGET orrery_demo_assets)
    list(APPEND _app_sources test_demo_assets.cpp)
    list(APPEND _app_libs orrery_demo_assets)
endif()
if(_app_libs)
    orrery_add_test(app_tests SOURCES ${_app_sources} LIBS ${_app_libs} LABELS cpu)
endif()
