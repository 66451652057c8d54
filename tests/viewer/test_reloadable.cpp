#include <orrery/viewer/reloadable.hpp>

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

using orrery::viewer::Reloadable;

namespace {

namespace fs = std::filesystem;

// A stand-in loader: the file must hold one integer.
orrery::Result<int> load_number(const fs::path& path) {
    std::ifstream in(path);
    int value = 0;
    if (!(in >> value)) {
        return orrery::Error{path.string(), 1, "expected a number"};
    }
    return value;
}

void write(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::trunc) << text;
}

} // namespace

TEST_CASE("a broken file on reload keeps the last good value and reports why") {
    const fs::path file = fs::path(ORRERY_TEST_OUTPUT_DIR) / "reloadable.txt";
    write(file, "7");
    auto opened = Reloadable<int>::open(file, load_number);
    REQUIRE(opened.ok());
    Reloadable<int>& value = *opened;
    CHECK(value.value() == 7);
    CHECK(value.generation() == 0);
    CHECK_FALSE(value.error().has_value());

    write(file, "oops");
    CHECK_FALSE(value.reload());
    CHECK(value.value() == 7);
    CHECK(value.generation() == 0);
    REQUIRE(value.error().has_value());
    CHECK(value.error()->describe() == file.string() + ":1: expected a number");

    write(file, "9");
    CHECK(value.reload());
    CHECK(value.value() == 9);
    CHECK(value.generation() == 1);
    CHECK_FALSE(value.error().has_value());
}

TEST_CASE("opening a broken file fails with the loader's error") {
    const fs::path file = fs::path(ORRERY_TEST_OUTPUT_DIR) / "reloadable-broken.txt";
    write(file, "x");
    const auto opened = Reloadable<int>::open(file, load_number);
    REQUIRE_FALSE(opened.ok());
    CHECK(opened.error().message == "expected a number");
}

TEST_CASE("a loaded value the acceptor refuses leaves the old one where it was") {
    const fs::path file = fs::path(ORRERY_TEST_OUTPUT_DIR) / "reloadable-accept.txt";
    std::ofstream(file) << 1;
    auto opened = Reloadable<int>::open(file, load_number);
    REQUIRE(opened.ok());
    Reloadable<int>& value = *opened;
    const int* address = &value.value();
    std::ofstream(file, std::ios::trunc) << 2;
    const int* seen = nullptr;
    CHECK_FALSE(value.reload([&](const int& candidate) -> orrery::Status {
        seen = &candidate;
        return orrery::Error{"gpu", 0, "does not upload"};
    }));
    CHECK(value.value() == 1);
    CHECK(&value.value() == address);
    CHECK(value.error()->describe() == "gpu: does not upload");
    // Accepted: the value is the very object the acceptor saw.
    CHECK(value.reload([&](const int& candidate) -> orrery::Status {
        seen = &candidate;
        return orrery::Ok{};
    }));
    CHECK(value.value() == 2);
    CHECK(&value.value() == seen);
    CHECK(value.generation() == 1);
}
