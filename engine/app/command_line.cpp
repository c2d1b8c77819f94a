#include "command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "repose/error.hpp"

namespace repose::app {
namespace {

constexpr const char* kCommandLine = "command line";

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool looks_like_number(const std::string& s) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

struct CommandLine::Impl {
  std::string command;
  CLI::App app;
  std::map<std::string, CLI::Option*> options;  // by name without dashes
  std::vector<std::string> option_names;        // the dashed ones, for suggestions

  Impl(const std::string& cmd, const std::string& about) : command(cmd), app("", cmd) {
    app.footer(about);
    app.get_formatter()->label("Usage", "usage");
    app.get_formatter()->column_width(32);
  }

  CLI::Option* find(const std::string& name) const {
    const auto it = options.find(name);
    if (it == options.end())
      throw std::logic_error("repose " + command + ": option '" + name + "' was not declared");
    return it->second;
  }

  // The first line of the help: what a usage error shows.
  std::string usage_line() const {
    const std::string h = app.help();
    const auto start = h.find("usage:");
    if (start == std::string::npos) return "";
    return h.substr(start, h.find('\n', start) - start);
  }

  int usage_error(const std::string& message) const {
    fmt::print(stderr, "{}: error: {}\n{}\nRun '{} --help' for the options.\n", command, message,
               usage_line(), command);
    return 2;
  }
};

CommandLine::CommandLine(const std::string& command, const std::string& about)
    : impl_(std::make_unique<Impl>(command, about)) {}

CommandLine::~CommandLine() = default;

void CommandLine::positional(const std::string& name, const std::string& help, bool required) {
  impl_->options[name] = impl_->app.add_option(name, help)->required(required)->expected(1);
}

void CommandLine::option(const std::string& name, const std::string& value_name,
                         const std::string& help, bool required) {
  impl_->options[name] = impl_->app.add_option("--" + name, help)
                             ->type_name(value_name)
                             ->expected(1)
                             ->multi_option_policy(CLI::MultiOptionPolicy::Throw)
                             ->required(required);
  impl_->option_names.push_back("--" + name);
}

void CommandLine::repeatable(const std::string& name, const std::string& value_name,
                             const std::string& help) {
  impl_->options[name] = impl_->app.add_option("--" + name, help)
                             ->type_name(value_name + " ...")
                             ->expected(1)
                             ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  impl_->option_names.push_back("--" + name);
}

void CommandLine::flag(const std::string& name, const std::string& help) {
  impl_->options[name] = impl_->app.add_flag("--" + name, help)->disable_flag_override();
  impl_->option_names.push_back("--" + name);
}

std::optional<int> CommandLine::parse(const std::vector<std::string>& args) {
  // A command that cannot run without arguments shows its whole help when given none.
  if (args.empty() && std::any_of(impl_->options.begin(), impl_->options.end(),
                                  [](const auto& o) { return o.second->get_required(); })) {
    fmt::print(stderr, "{}", impl_->app.help());
    return 2;
  }
  // CLI11 would report a missing required option before an unknown one; a typo of that very
  // option ("--outt X") is the likelier story, so unknown options are looked for first. A value
  // that starts with '-' ("--step-box -5,5,-5,5") is joined to its option as "--name=value",
  // the form CLI11 cannot mistake for an option.
  std::vector<std::string> words;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") {
      words.insert(words.end(), args.begin() + static_cast<std::ptrdiff_t>(i), args.end());
      break;
    }
    if (a == "-h" || a == "--help" || a.size() < 2 || a[0] != '-' || looks_like_number(a)) {
      words.push_back(a);
      continue;
    }
    const std::string dashed = a.substr(0, a.find('='));
    if (std::find(impl_->option_names.begin(), impl_->option_names.end(), dashed) ==
        impl_->option_names.end()) {
      std::string message = fmt::format("{}: field '{}': unknown option", kCommandLine, dashed);
      if (const auto near = closest_name(dashed, impl_->option_names))
        message += fmt::format(" (did you mean '{}'?)", *near);
      return impl_->usage_error(message);
    }
    const bool takes_value = impl_->options.at(dashed.substr(2))->get_expected_max() > 0;
    if (!takes_value && a.find('=') != std::string::npos)
      return impl_->usage_error(fmt::format(
          "{}: field '{}': takes no value (a switch: give '{}' alone)", kCommandLine, dashed,
          dashed));
    const auto is_option = [&](const std::string& w) {
      const std::string d = w.substr(0, w.find('='));
      return d == "-h" || d == "--help" ||
             std::find(impl_->option_names.begin(), impl_->option_names.end(), d) !=
                 impl_->option_names.end();
    };
    if (takes_value && a.find('=') == std::string::npos && i + 1 < args.size() &&
        args[i + 1].size() > 1 && args[i + 1][0] == '-' && !is_option(args[i + 1])) {
      words.push_back(a + "=" + args[++i]);
      continue;
    }
    words.push_back(a);
  }
  std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11 consumes from the back
  try {
    impl_->app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    fmt::print("{}", impl_->app.help());
    return 0;
  } catch (const CLI::ParseError& e) {
    return impl_->usage_error(fmt::format("{}: {}", kCommandLine, e.what()));
  }
  return std::nullopt;
}

std::string CommandLine::help() const {
  return impl_->app.help();
}

std::optional<std::string> CommandLine::get(const std::string& name) const {
  const auto* o = impl_->find(name);
  if (o->count() == 0 || o->results().empty()) return std::nullopt;
  return o->results().front();
}

std::string CommandLine::get_or(const std::string& name, const std::string& fallback) const {
  return get(name).value_or(fallback);
}

std::string CommandLine::required(const std::string& name) const {
  const auto v = get(name);
  if (!v) throw InputError(kCommandLine, "--" + name, "required option missing");
  return *v;
}

double CommandLine::number_or(const std::string& name, double fallback) const {
  const auto v = get(name);
  return v ? parse_number(*v, "--" + name) : fallback;
}

std::vector<std::string> CommandLine::all(const std::string& name) const {
  const auto* o = impl_->find(name);
  return o->count() == 0 ? std::vector<std::string>{} : o->results();
}

bool CommandLine::has(const std::string& name) const {
  return impl_->find(name)->count() > 0;
}

std::pair<std::string, std::string> split_assignment(const std::string& text,
                                                     const std::string& option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw InputError(kCommandLine, option, "expected NAME=VALUE, got '" + text + "'");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

double parse_number(const std::string& text, const std::string& option) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) {
    throw InputError(kCommandLine, option, "'" + text + "' is not a finite number");
  }
  return v;
}

long long parse_integer(const std::string& text, const std::string& option, long long lo,
                        long long hi) {
  const double v = parse_number(text, option);
  if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::floor(v))
    throw InputError(kCommandLine, option,
                     fmt::format("'{}' is not an integer in {}..{}", text, lo, hi));
  return static_cast<long long>(v);
}

std::optional<std::string> closest_name(const std::string& word,
                                        const std::vector<std::string>& known) {
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(word, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

}  // namespace repose::app
