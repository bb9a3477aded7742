#pragma once
// Errors seastrip throws. Physics code throws these with what was wrong; io and
// apps add where (file, line, field) before the message reaches a person.

#include <stdexcept>
#include <string>

namespace seastrip {

// Any failure seastrip reports on purpose (as opposed to a bug).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input: names the source (a file, or "command line"), the place in it
// (line, field) and what was expected. what() is the full message
//   "<source>:<location>: <message>"
// so it can go to stderr as it is.
class InputError : public Error {
 public:
  InputError(std::string source, std::string location, std::string message);

  const std::string& source() const noexcept { return source_; }
  const std::string& location() const noexcept { return location_; }
  const std::string& message() const noexcept { return message_; }

 private:
  std::string source_;
  std::string location_;
  std::string message_;
};

// A value of an options struct outside its range, from the struct's
// validate(): names the struct, the field and the broken constraint (with the
// value), e.g. "CloseFitOptions::panels: expected at least 2, got 1". A reader
// that filled the struct from a file maps field() back to its key and line.
class OptionError : public Error {
 public:
  OptionError(std::string options, std::string field, std::string constraint);

  const std::string& options() const noexcept { return options_; }
  const std::string& field() const noexcept { return field_; }
  const std::string& constraint() const noexcept { return constraint_; }

 private:
  std::string options_;
  std::string field_;
  std::string constraint_;
};

// A geometric problem of the hull itself (open below the waterline, empty,
// draft above the deck...). The message says where.
class GeometryError : public Error {
 public:
  using Error::Error;
};

}  // namespace seastrip
