// The catalog of every settings table: see sil/run/settings.hpp.
#include "sil/run/settings.hpp"

#include "sil/plant/station_settings.hpp"
#include "sil/sensing/sensing_settings.hpp"
#include "sil/vehicle/law_settings.hpp"

namespace sil {

const SettingCatalog& setting_catalog() {
    static const SettingCatalog catalog = [] {
        std::vector<SettingTable> tables = law_setting_tables();
        for (SettingTable& t : sensing_setting_tables())
            tables.push_back(std::move(t));
        tables.push_back(station_setting_table());
        return SettingCatalog(std::move(tables));
    }();
    return catalog;
}

Setting parse_setting(const std::string& text) { return setting_catalog().parse(text); }

std::vector<Setting> normalise_settings(const std::vector<Setting>& settings) {
    return setting_catalog().normalise(settings);
}

std::string setting_text(const Setting& setting) { return setting_catalog().text(setting); }

std::string settings_text(const std::vector<Setting>& settings) { return setting_catalog().text(settings); }

std::vector<Setting> parse_settings_list(const std::vector<std::string>& items) {
    return setting_catalog().parse_list(items);
}

std::string setting_table_text(const std::string& table) { return setting_catalog().table_text(table); }

bool is_law_table(int table_id) { return table_id > 0 && table_id < kFirstBenchTableId; }

}  // namespace sil
