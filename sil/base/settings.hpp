// The settings a user sets away from their defaults (`--set TABLE.PARAM=VALUE`): one table format
// and one parser for every table of the bench, the laws' (libdock's descriptor tables, through
// sil/vehicle/law_settings.hpp) and the sensors', the navigation's and the station's
// (sil/sensing/sensing_settings.hpp, sil/plant/station_settings.hpp), gathered by
// sil/run/settings.hpp. A setting is (table, row, value); its canonical text "table.param=value"
// is what RUN_RESULT.law_settings and the sweep manifest record (docs/parameters.md).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sil {

/// One parameter set away from its default: a row of one table.
struct Setting {
    int table_id = 0;         ///< SettingTable::id: a law's dock_method_t 1..N, a bench table's kFirstBenchTableId + k
    std::uint32_t index = 0;  ///< the row of that table
    double value = 0.0;       ///< the value (a choice row: the choice's number; a float row: a float's value)
};

/// Ids of the bench's own tables (after the laws' dock_method_t ids).
constexpr int kFirstBenchTableId = 101;

/// One row of a table, as the command line, the manifest and --list-params see it.
struct SettingRow {
    std::string name;                  ///< e.g. "lookahead_m", "phase_sigma_rad"
    std::string unit;                  ///< e.g. "m", "rad", "1"
    bool choice = false;               ///< a choice row: values 0 .. choices.size() - 1
    std::vector<std::string> choices;  ///< a choice row: the names of the values
    double min_value = 0.0;            ///< allowed range, inclusive
    double max_value = 0.0;
    double default_value = 0.0;
    bool single_precision = false;   ///< a float row (libdock's): values are rounded to float first
    std::string min_text, max_text;  ///< how a bound is shown ("0 (exclusive)", "any"); empty: the number
    std::string fixed;               ///< not settable: why ("the guidance period, set by the loop (0.1 s)")
    std::string source;              ///< where the default comes from (the bench's tables; docs/parameters.md)
};

/// A row index and the value a set of settings gives it (the other rows keep their defaults).
using SettingValues = std::vector<std::pair<std::uint32_t, double>>;

/// One table: its name (the TABLE of TABLE.PARAM) and rows, and the check of a whole set of its
/// values against each other (e.g. libdock's own rule between a law's parameters); the check
/// throws std::invalid_argument with the reason.
struct SettingTable {
    int id = 0;
    std::string name;  ///< "pure-pursuit", "usbl", ...
    std::string what;  ///< one line: what the table sets ("the USBL, both models", ...)
    std::vector<SettingRow> rows;
    std::function<void(const SettingValues&)> check;
};

/// A list of tables and the one parser and printer over them.
class SettingCatalog {
  public:
    explicit SettingCatalog(std::vector<SettingTable> tables);

    const std::vector<SettingTable>& tables() const { return tables_; }
    /// The table of an id or a name; throws std::invalid_argument naming every table.
    const SettingTable& table(int id) const;
    const SettingTable& table(const std::string& name) const;

    /// Parses "TABLE.PARAM=VALUE" (a choice row takes a choice name or its number). Throws
    /// std::invalid_argument naming the parameter and its range for an unknown table or parameter,
    /// a row that is not settable, a malformed, non-finite or out-of-range value.
    Setting parse(const std::string& text) const;
    /// The last setting of a row wins, values equal to the default are dropped, the rest sorted by
    /// table id then row; then each table's check on its whole set. Throws std::invalid_argument.
    std::vector<Setting> normalise(const std::vector<Setting>& settings) const;
    /// "table.param=value" (the shortest text that parses back to the same value; choices by name).
    std::string text(const Setting& setting) const;
    /// The texts joined by ';', in the order given.
    std::string text(const std::vector<Setting>& settings) const;
    /// Parses the texts back (a manifest's list) and checks they are in the canonical form
    /// (normalise's order, no defaults, no repeats); throws std::invalid_argument.
    std::vector<Setting> parse_list(const std::vector<std::string>& items) const;
    /// One table for --list-params: a line per row with unit, range (or the choices), default and
    /// (for the bench's tables) the source.
    std::string table_text(const std::string& name) const;
    /// "name (range lo .. hi unit, default d)" or "name (one of a, b; default a)".
    static std::string describe(const SettingRow& row);
    /// The text of a value of a row (a choice's name; the shortest float or double text).
    static std::string value_text(const SettingRow& row, double value);

  private:
    std::vector<SettingTable> tables_;
};

/// The values of a setting list for one table, in the list's order (for a table's own apply).
SettingValues values_of(const std::vector<Setting>& settings, int table_id);

}  // namespace sil
