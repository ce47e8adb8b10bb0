// Scene reading and validation: our own line scanner in front of
// ParameterHandler, so that every error carries file, line and entry.
#include "solver/core/scene.h"

#include "solver/core/input_error.h"
#include "solver/core/json_errors.h"
#include "solver/core/printable.h"
#include "solver/io/text_file.h"

#include <deal.II/base/patterns.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace solver::core
{
  namespace
  {
    using dealii::ParameterHandler;

    std::string
    trim(const std::string &text)
    {
      const auto begin = text.find_first_not_of(" \t\r\n");
      if (begin == std::string::npos)
        return "";
      const auto end = text.find_last_not_of(" \t\r\n");
      return text.substr(begin, end - begin + 1);
    }

    std::string
    join(const std::vector<std::string> &parts, const std::string &last = "")
    {
      std::string path;
      for (const auto &part : parts)
        path += (path.empty() ? "" : "/") + part;
      if (!last.empty())
        path += (path.empty() ? "" : "/") + last;
      return path;
    }

    std::vector<std::string>
    split_path(const std::string &path)
    {
      std::vector<std::string> parts;
      std::stringstream        in(path);
      for (std::string part; std::getline(in, part, '/');)
        parts.push_back(trim(part));
      return parts;
    }

    unsigned
    edit_distance(const std::string &a, const std::string &b)
    {
      std::vector<unsigned> row(b.size() + 1);
      for (unsigned j = 0; j <= b.size(); ++j)
        row[j] = j;
      for (unsigned i = 1; i <= a.size(); ++i)
        {
          unsigned diagonal = row[0];
          row[0]            = i;
          for (unsigned j = 1; j <= b.size(); ++j)
            {
              const unsigned above = row[j];
              row[j]               = std::min({row[j] + 1,
                                               row[j - 1] + 1,
                                               diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
              diagonal             = above;
            }
        }
      return row[b.size()];
    }

    /// "; did you mean 'x'?" for the closest candidate, if close enough.
    template <typename Range>
    std::string
    suggestion(const std::string &wrong, const Range &candidates)
    {
      std::string best;
      unsigned    best_distance = ~0u;
      for (const std::string &candidate : candidates)
        {
          const unsigned d = edit_distance(wrong, candidate);
          if (d < best_distance)
            {
              best_distance = d;
              best          = candidate;
            }
        }
      const unsigned tolerance =
        std::max<unsigned>(3, static_cast<unsigned>(wrong.size() / 3));
      return best_distance <= tolerance ? "; did you mean '" + best + "'?" : "";
    }

    /// deal.II's pattern text with its limits made readable.
    std::string
    readable_pattern(std::string description)
    {
      for (const std::string limit : {"MAX_DOUBLE", "MAX_INT"})
        for (auto at = description.find(limit); at != std::string::npos;
             at      = description.find(limit))
          description.replace(at, limit.size(), "inf");
      return description;
    }

    /// Splits "[unit] text" into its unit and its text.
    std::pair<std::string, std::string>
    unit_and_text(const std::string &documentation)
    {
      if (!documentation.empty() && documentation[0] == '[')
        {
          const auto close = documentation.find(']');
          if (close != std::string::npos)
            return {documentation.substr(1, close - 1),
                    trim(documentation.substr(close + 1))};
        }
      return {"-", documentation};
    }

    void
    write_wrapped_comment(std::ostream      &out,
                          const std::string &indent,
                          const std::string &text)
    {
      std::istringstream words(text);
      std::string        line;
      for (std::string word; words >> word;)
        {
          if (!line.empty() && indent.size() + line.size() + word.size() > 76)
            {
              out << indent << "# " << line << '\n';
              line.clear();
            }
          line += (line.empty() ? "" : " ") + word;
        }
      if (!line.empty())
        out << indent << "# " << line << '\n';
    }
  } // namespace

  Scene::Scene(const Declarer &declare)
  {
    declare(prm_);

    // The declared tree, in declaration order, tells which subsections and
    // entries exist and with which defaults, patterns and documentation.
    std::stringstream json;
    prm_.print_parameters(json,
                          static_cast<ParameterHandler::OutputStyle>(
                            ParameterHandler::JSON |
                            ParameterHandler::KeepDeclarationOrder));
    const auto tree = nlohmann::ordered_json::parse(json.str());

    const std::function<void(const nlohmann::ordered_json &,
                             std::vector<std::string> &)>
      walk = [&](const nlohmann::ordered_json &node,
                 std::vector<std::string>     &path) {
        for (const auto &[key, value] : node.items())
          {
            if (value.contains("pattern_description"))
              {
                const std::string full = join(path, key);
                entries_[full]         = {
                          value["default_value"].get<std::string>(),
                          value["documentation"].get<std::string>(),
                          value["pattern_description"].get<std::string>()};
                entry_order_.push_back(full);
              }
            else
              {
                path.push_back(key);
                subsections_.push_back(join(path));
                walk(value, path);
                path.pop_back();
              }
          }
      };
    std::vector<std::string> path;
    walk(tree, path);
  }

  void
  Scene::read(const std::filesystem::path &file)
  {
    file_ = file.string();
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
      throw InputError(file_, 0, "", "scene file not found");
    if (file.extension() == ".json")
      read_json(file);
    else
      {
        std::vector<std::string> subsection;
        read_prm(file, subsection, 0);
      }
  }

  void
  Scene::read_prm(const std::filesystem::path &file,
                  std::vector<std::string>    &subsection,
                  const unsigned               include_depth)
  {
    const std::string source = file.string();
    std::ifstream     in(file);
    if (!in)
      throw InputError(source, 0, "", "cannot open scene file");

    std::vector<unsigned> opened_at;
    // An entry set twice in one file keeps one value silently (the JSON
    // reader refuses the same); a file that includes another may override
    // the included file's entries, which is what includes are for.
    std::map<std::string, unsigned> first_set_at;
    const std::size_t               outer_depth = subsection.size();
    std::string                     raw, statement;
    unsigned                        line = 0, statement_line = 0;
    while (std::getline(in, raw))
      {
        ++line;
        std::string text = raw.substr(0, raw.find('#'));
        text             = trim(text);
        if (statement.empty())
          statement_line = line;
        if (!text.empty() && text.back() == '\\')
          {
            statement += text.substr(0, text.size() - 1);
            if (!in.eof() && in.peek() != EOF)
              continue;
            text.clear();
          }
        statement = trim(statement + text);
        if (statement.empty())
          continue;

        const Location where{source, statement_line};
        const auto     keyword_end = statement.find_first_of(" \t");
        std::string    keyword     = statement.substr(0, keyword_end);
        std::transform(keyword.begin(),
                       keyword.end(),
                       keyword.begin(),
                       [](unsigned char c) { return std::tolower(c); });
        const std::string rest = keyword_end == std::string::npos
                                   ? ""
                                   : trim(statement.substr(keyword_end));
        if (keyword == "subsection")
          {
            if (rest.empty() || rest.find('/') != std::string::npos)
              throw InputError(
                source,
                statement_line,
                rest,
                "a subsection name must be non-empty and without '/'");
            subsection.push_back(rest);
            const std::string path = join(subsection);
            if (std::find(subsections_.begin(), subsections_.end(), path) ==
                subsections_.end())
              throw InputError(source,
                               statement_line,
                               path,
                               "unknown subsection" +
                                 suggestion(path, subsections_));
            opened_at.push_back(statement_line);
          }
        else if (keyword == "end" && rest.empty())
          {
            if (opened_at.empty())
              throw InputError(source,
                               statement_line,
                               "",
                               "'end' without a matching 'subsection'");
            subsection.pop_back();
            opened_at.pop_back();
          }
        else if (keyword == "set")
          {
            const auto equal = rest.find('=');
            if (equal == std::string::npos)
              throw InputError(source,
                               statement_line,
                               "",
                               "expected 'set <entry> = <value>'");
            const std::string name = trim(rest.substr(0, equal));
            const std::string path = join(subsection, name);
            const auto first       = first_set_at.emplace(path, statement_line);
            if (!first.second)
              throw InputError(source,
                               statement_line,
                               path,
                               "set twice in this file (first on line " +
                                 std::to_string(first.first->second) + ")");
            set_entry(subsection, name, trim(rest.substr(equal + 1)), where);
          }
        else if (keyword == "include")
          {
            if (include_depth > 8)
              throw InputError(source,
                               statement_line,
                               "",
                               "includes nest too deep");
            const auto included = file.parent_path() / rest;
            if (!std::filesystem::is_regular_file(included))
              throw InputError(source,
                               statement_line,
                               "",
                               "included file '" + included.string() +
                                 "' not found");
            read_prm(included, subsection, include_depth + 1);
          }
        else
          throw InputError(source,
                           statement_line,
                           "",
                           "cannot read '" + statement +
                             "' (expected 'subsection', 'set', 'end', "
                             "'include' or a # comment)");
        statement.clear();
      }
    if (!opened_at.empty())
      throw InputError(source,
                       opened_at.back(),
                       join(subsection),
                       "subsection is not closed by 'end'");
    if (subsection.size() != outer_depth)
      throw InputError(source, line, "", "unbalanced subsections");
  }

  void
  Scene::read_json(const std::filesystem::path &file)
  {
    const std::string source  = file.string();
    const std::string text    = io::read_text_file(file);
    const auto        line_of = [&text](const std::size_t offset) {
      return io::line_at(text, offset);
    };

    // JSON allows a key twice and keeps the last; a scene must not, since
    // one of the two values would be silently lost.
    struct DuplicateKey
    {
      std::string key;
    };
    std::vector<std::set<std::string>> keys_of_open_objects;
    const auto                         reject_duplicates =
      [&](const int                           depth,
          const nlohmann::json::parse_event_t event,
          nlohmann::ordered_json             &parsed) {
        (void)depth;
        using Event = nlohmann::json::parse_event_t;
        if (event == Event::object_start)
          keys_of_open_objects.emplace_back();
        else if (event == Event::object_end)
          keys_of_open_objects.pop_back();
        else if (event == Event::key && !keys_of_open_objects.back()
                                           .insert(parsed.get<std::string>())
                                           .second)
          throw DuplicateKey{parsed.get<std::string>()};
        return true;
      };

    nlohmann::ordered_json tree;
    try
      {
        tree =
          nlohmann::ordered_json::parse(text, reject_duplicates, true, true);
      }
    catch (const DuplicateKey &duplicate)
      {
        const std::string quoted = "\"" + duplicate.key + "\"";
        const std::size_t first  = text.find(quoted);
        const std::size_t second = text.find(quoted, first + 1);
        throw InputError(source,
                         line_of(second == std::string::npos ? first : second),
                         duplicate.key,
                         "key given twice in the same object");
      }
    catch (const nlohmann::json::parse_error &error)
      {
        throw InputError(source,
                         json_error_line(text, error),
                         "",
                         "malformed JSON");
      }
    catch (const nlohmann::json::out_of_range &error)
      {
        throw InputError(source,
                         json_error_line(text, error),
                         "",
                         "a number out of the range of a double");
      }
    if (!tree.is_object())
      throw InputError(source, 1, "", "a JSON scene must be an object");

    // Keys are located by scanning forward through the text in document
    // order, which ordered_json preserves.
    std::size_t cursor = 0;
    const std::function<void(const nlohmann::ordered_json &,
                             std::vector<std::string> &)>
      walk = [&](const nlohmann::ordered_json &node,
                 std::vector<std::string>     &path) {
        for (const auto &[key, value] : node.items())
          {
            const auto at = text.find("\"" + key + "\"", cursor);
            if (at != std::string::npos)
              cursor = at + key.size() + 2;
            const Location where{source,
                                 line_of(at == std::string::npos ? cursor
                                                                 : at)};

            const bool is_leaf =
              !value.is_object() ||
              (value.contains("value") && !value["value"].is_object());
            if (!is_leaf)
              {
                path.push_back(key);
                const std::string full = join(path);
                if (std::find(subsections_.begin(), subsections_.end(), full) ==
                    subsections_.end())
                  throw InputError(where.source,
                                   where.line,
                                   full,
                                   "unknown subsection" +
                                     suggestion(full, subsections_));
                walk(value, path);
                path.pop_back();
                continue;
              }
            const auto &leaf = value.is_object() ? value["value"] : value;
            if (leaf.is_array() || leaf.is_null())
              throw InputError(where.source,
                               where.line,
                               join(path, key),
                               "expected a string, number or boolean");
            set_entry(path,
                      key,
                      leaf.is_string() ? leaf.get<std::string>() : leaf.dump(),
                      where);
          }
      };
    std::vector<std::string> path;
    walk(tree, path);
  }

  void
  Scene::override_entry(const std::string &assignment)
  {
    const auto equal = assignment.find('=');
    if (equal == std::string::npos)
      throw InputError("--set", 0, assignment, "expected section/entry=value");
    std::vector<std::string> path = split_path(assignment.substr(0, equal));
    const std::string        name = path.empty() ? "" : path.back();
    if (!path.empty())
      path.pop_back();
    set_entry(path, name, trim(assignment.substr(equal + 1)), {"--set", 0});
  }

  void
  Scene::set_entry(const std::vector<std::string> &subsection,
                   const std::string              &name,
                   const std::string              &value,
                   const Location                 &where)
  {
    for (const auto &part : subsection)
      if (part.empty() || part.find('/') != std::string::npos)
        throw InputError(where.source,
                         where.line,
                         join(subsection, name),
                         "empty or '/' in a subsection name");
    if (name.empty() || name.find('/') != std::string::npos)
      throw InputError(
        where.source,
        where.line,
        join(subsection, name),
        "an entry name must be non-empty and without '/' (use subsections)");
    const std::string path  = join(subsection, name);
    const auto        entry = entries_.find(path);
    if (entry == entries_.end())
      throw InputError(where.source,
                       where.line,
                       path,
                       "unknown entry" + suggestion(path, entry_order_));

    const auto pattern =
      dealii::Patterns::pattern_factory(entry->second.pattern_description);
    if (!pattern->match(value))
      throw InputError(where.source,
                       where.line,
                       path,
                       "value '" + printable(value, 80) +
                         "' is not allowed, expected " +
                         readable_pattern(entry->second.pattern_description));

    for (const auto &s : subsection)
      prm_.enter_subsection(s);
    prm_.set(name, value);
    for (std::size_t i = 0; i < subsection.size(); ++i)
      prm_.leave_subsection();
    set_at_[path] = where;
  }

  void
  Scene::parse(const Parser &parse) const
  {
    try
      {
        parse(prm_);
      }
    catch (const InputError &error)
      {
        throw locate(error);
      }
  }

  InputError
  Scene::locate(const InputError &error) const
  {
    if (!error.file().empty())
      return error;
    const auto where = set_at_.find(error.entry());
    if (where != set_at_.end())
      return error.located_at(where->second.source, where->second.line);
    return error.located_at(file_.empty() ? "defaults" : file_, 0);
  }

  std::filesystem::path
  Scene::resolve_path(const std::string &entry, const std::string &value) const
  {
    const std::filesystem::path path(value);
    const auto                  where = set_at_.find(entry);
    if (path.is_absolute() || where == set_at_.end() ||
        where->second.source == "--set")
      return path;
    return std::filesystem::path(where->second.source).parent_path() / path;
  }

  void
  Scene::print(std::ostream &out) const
  {
    out << "# heartloop scene: every entry, its value, default, allowed "
           "values and unit.\n";
    if (!file_.empty())
      out << "# Values from " << file_ << " and the defaults.\n";

    std::vector<std::string> open;
    for (const std::string &path : entry_order_)
      {
        std::vector<std::string> parts = split_path(path);
        const std::string        name  = parts.back();
        parts.pop_back();

        std::size_t common = 0;
        while (common < open.size() && common < parts.size() &&
               open[common] == parts[common])
          ++common;
        while (open.size() > common)
          {
            open.pop_back();
            out << std::string(2 * open.size(), ' ') << "end\n";
          }
        while (open.size() < parts.size())
          {
            out << '\n'
                << std::string(2 * open.size(), ' ') << "subsection "
                << parts[open.size()] << '\n';
            open.push_back(parts[open.size()]);
          }

        for (const auto &s : parts)
          prm_.enter_subsection(s);
        const std::string value = prm_.get(name);
        for (std::size_t i = 0; i < parts.size(); ++i)
          prm_.leave_subsection();

        const Entry &entry      = entries_.at(path);
        const auto [unit, text] = unit_and_text(entry.documentation);
        const std::string indent(2 * open.size(), ' ');
        out << '\n';
        write_wrapped_comment(out, indent, text);
        out << indent << "# unit: " << unit << "; default: "
            << (entry.default_value.empty() ? "(empty)" : entry.default_value)
            << "; allowed: " << readable_pattern(entry.pattern_description)
            << '\n'
            << indent << "set " << name << " = " << value << '\n';
      }
    while (!open.empty())
      {
        open.pop_back();
        out << std::string(2 * open.size(), ' ') << "end\n";
      }
  }
} // namespace solver::core
