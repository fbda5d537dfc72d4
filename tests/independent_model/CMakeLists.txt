# The independent, deliberately simpler track code the bench judges in tests/test_independent_model.cpp
# (docs/external-results.md#worked-example-a-simpler-code). A test helper only: it links none of
# railvv's libraries, so that nothing of railvv's model reaches its results.
add_executable(railvv_independent_track main.cpp euler_ring.cpp track_scenario.cpp)
target_link_libraries(railvv_independent_track PRIVATE Eigen3::Eigen tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json railvv_warnings)
