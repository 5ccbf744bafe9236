// The one instantiation of the schema walks over the whole case (declared extern in
// case_config.hpp).
#include "app/case_config.hpp"

namespace hstsim::io {
template void readConfig<app::CaseConfig>(const ConfigNode&, app::CaseConfig&, const std::string&);
template std::string writeConfig<app::CaseConfig>(const app::CaseConfig&);
template std::string documentSchema<app::CaseConfig>(const app::CaseConfig&, const std::string&);
}  // namespace hstsim::io
