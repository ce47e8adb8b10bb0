// Reading the RDQ18-ANN weights: small comma-separated files, checked entry
// by entry so that a damaged asset is reported at its line and column.
#include "solver/activation/rdq18_ann.h"

#include "solver/core/input_error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

namespace solver::activation
{
  namespace
  {
    /// One non-blank line of a CSV file: its 1-based line number and the
    /// comma-separated fields.
    struct CsvRow
    {
      unsigned                 line;
      std::vector<std::string> fields;
    };

    std::string
    trim(const std::string &text)
    {
      const char *blanks = " \t\r\n";
      const auto  first  = text.find_first_not_of(blanks);
      if (first == std::string::npos)
        return "";
      return text.substr(first, text.find_last_not_of(blanks) - first + 1);
    }

    /// The non-blank rows of @p path. Blank lines are skipped (a trailing
    /// newline is common) but still counted, so line numbers stay right.
    std::vector<CsvRow>
    read_rows(const std::filesystem::path &path, const std::string &name)
    {
      std::ifstream stream(path);
      if (!stream)
        throw core::InputError(path.string(),
                               0,
                               name,
                               "cannot be read (missing file?)");
      std::vector<CsvRow> rows;
      std::string         text;
      unsigned            line = 0;
      while (std::getline(stream, text))
        {
          ++line;
          if (trim(text).empty())
            continue;
          CsvRow      row{line, {}};
          std::size_t start = 0;
          while (true)
            {
              const std::size_t comma = text.find(',', start);
              row.fields.push_back(trim(text.substr(start, comma - start)));
              if (comma == std::string::npos)
                break;
              start = comma + 1;
            }
          rows.push_back(std::move(row));
        }
      return rows;
    }

    /// A finite number filling the whole field, else InputError.
    double
    to_number(const std::filesystem::path &path,
              const std::string           &name,
              const CsvRow                &row,
              const std::size_t            row_index,
              const std::size_t            column_index)
    {
      const std::string &field = row.fields[column_index];
      const std::string entry = name + " row " + std::to_string(row_index + 1) +
                                " column " + std::to_string(column_index + 1);
      char *end          = nullptr;
      errno              = 0;
      const double value = field.empty() ? 0 : std::strtod(field.c_str(), &end);
      if (field.empty() || end != field.c_str() + field.size() || errno != 0 ||
          !std::isfinite(value))
        throw core::InputError(path.string(),
                               row.line,
                               entry,
                               "'" + field + "' is not a finite number");
      return value;
    }

    /// The n_rows x n_columns matrix stored in @p name, one row per line.
    template <std::size_t n_rows, std::size_t n_columns>
    std::array<std::array<double, n_columns>, n_rows>
    read_matrix(const std::filesystem::path &folder, const std::string &name)
    {
      const std::filesystem::path path = folder / name;
      const std::vector<CsvRow>   rows = read_rows(path, name);
      if (rows.size() != n_rows)
        throw core::InputError(path.string(),
                               rows.empty() ? 0 : rows.back().line,
                               name,
                               "has " + std::to_string(rows.size()) +
                                 " rows, expected " + std::to_string(n_rows) +
                                 " (one per output neuron)");
      std::array<std::array<double, n_columns>, n_rows> matrix;
      for (std::size_t i = 0; i < n_rows; ++i)
        {
          if (rows[i].fields.size() != n_columns)
            throw core::InputError(path.string(),
                                   rows[i].line,
                                   name + " row " + std::to_string(i + 1),
                                   "has " +
                                     std::to_string(rows[i].fields.size()) +
                                     " columns, expected " +
                                     std::to_string(n_columns));
          for (std::size_t j = 0; j < n_columns; ++j)
            matrix[i][j] = to_number(path, name, rows[i], i, j);
        }
      return matrix;
    }

    /// The n values stored in @p name, on one row or one per line.
    template <std::size_t n>
    std::array<double, n>
    read_vector(const std::filesystem::path &folder, const std::string &name)
    {
      const std::filesystem::path path = folder / name;
      const std::vector<CsvRow>   rows = read_rows(path, name);
      if (rows.size() == 1 && n != 1)
        {
          const auto matrix = read_matrix<1, n>(folder, name);
          return matrix[0];
        }
      const auto            column = read_matrix<n, 1>(folder, name);
      std::array<double, n> values;
      for (std::size_t i = 0; i < n; ++i)
        values[i] = column[i][0];
      return values;
    }
  } // namespace

  Rdq18Ann
  Rdq18Ann::load(const std::string &folder)
  {
    const std::filesystem::path path(folder);
    Rdq18Ann                    network;
    network.weights_0_ = read_matrix<n_hidden, n_inputs>(path, "weights_0.csv");
    network.weights_1_ = read_matrix<n_hidden, n_hidden>(path, "weights_1.csv");
    network.weights_2_ = read_matrix<n_states, n_hidden>(path, "weights_2.csv");
    network.biases_0_  = read_vector<n_hidden>(path, "biases_0.csv");
    network.biases_1_  = read_vector<n_hidden>(path, "biases_1.csv");
    network.biases_2_  = read_vector<n_states>(path, "biases_2.csv");
    network.initial_state_ = read_vector<n_states>(path, "initial_state.csv");
    return network;
  }
} // namespace solver::activation
