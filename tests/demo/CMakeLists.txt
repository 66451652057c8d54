# The demo's generated content (label cpu): the asteroid belt and the procedural textures.
orrery_add_test(demo_tests
    SOURCES test_demo_assets.cpp
    LIBS orrery::demo
    LABELS cpu)
