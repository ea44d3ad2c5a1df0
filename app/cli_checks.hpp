#pragma once
// CLI11 flag-value checks shared by isph-render and isph-compare, with messages in the project's
// "expected ..., got ..." form.
#include <CLI/CLI.hpp>
#include <cmath>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

namespace isph::cli {

/// An integer in [lo, hi].
inline CLI::Validator integer_in(long lo, long hi, const std::string& label) {
    return CLI::Validator(
        [lo, hi](std::string& v) -> std::string {
            try {
                std::size_t used = 0;
                const long n = std::stol(v, &used);
                if (used == v.size() && n >= lo && n <= hi) return {};
            } catch (const std::exception&) {
            }
            return "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                   "], got '" + v + "'";
        },
        label);
}

/// A finite number accepted by `ok`; `expected` completes "expected ..." in the message.
template <class Ok>
CLI::Validator number_where(Ok ok, const std::string& expected, const std::string& label) {
    return CLI::Validator(
        [ok, expected](std::string& v) -> std::string {
            try {
                std::size_t used = 0;
                const double x = std::stod(v, &used);
                if (used == v.size() && std::isfinite(x) && ok(x)) return {};
            } catch (const std::exception&) {
            }
            return "expected " + expected + ", got '" + v + "'";
        },
        label);
}

/// Parses the command line; returns the exit code when the program should stop here (help or
/// version printed: 0; a parse error, reported on stderr with a pointer to --help:
/// `bad_input`), nothing when it should go on.
inline std::optional<int> parse(CLI::App& app, int argc, char** argv, const std::string& prog,
                                int bad_input) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << prog << ": " << e.what() << "\nRun '" << prog << " --help' for the usage.\n";
        return bad_input;
    }
    return std::nullopt;
}

}  // namespace isph::cli
