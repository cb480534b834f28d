// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Command-line flags of the form `--name value` or `--name=value`; a flag
// may repeat (e.g. --method). Unknown flags are errors, so a typo never
// silently falls back to a default.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace colmap {
namespace dvp_eval {

class Flags {
 public:
  // args: the arguments after the program (and subcommand) name.
  // known: every accepted flag name, without the leading dashes.
  Flags(const std::vector<std::string>& args,
        const std::vector<std::string>& known);

  bool Has(const std::string& name) const;
  std::string Get(const std::string& name,
                  const std::string& default_value) const;
  // Throws naming the flag when it is absent.
  std::string GetRequired(const std::string& name) const;
  std::vector<std::string> GetAll(const std::string& name) const;
  double GetDouble(const std::string& name, double default_value) const;
  int GetInt(const std::string& name, int default_value) const;
  // Comma-separated.
  std::vector<double> GetDoubles(const std::string& name,
                                 const std::vector<double>& default_value) const;
  std::vector<std::string> GetStrings(const std::string& name) const;

 private:
  std::map<std::string, std::vector<std::string>> values_;
};

}  // namespace dvp_eval
}  // namespace colmap
