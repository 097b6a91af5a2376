#pragma once
// Errors the user can act on: they name the file, the line or element, and what is wrong.

#include <stdexcept>
#include <string>

namespace origamic {

/// Bad input from a file: `file`, an optional `location` ("line 12", "face 7", "header"), a message.
class InputError : public std::runtime_error {
public:
    InputError(std::string file, std::string location, const std::string& message)
        : std::runtime_error(compose(file, location, message)), file_(std::move(file)),
          location_(std::move(location)), message_(message)
    {
    }
    const std::string& file() const { return file_; }
    const std::string& location() const { return location_; }
    const std::string& message() const { return message_; }

private:
    static std::string compose(const std::string& file, const std::string& location, const std::string& message)
    {
        std::string s = file;
        if (!location.empty()) s += ": " + location;
        return s + ": " + message;
    }
    std::string file_, location_, message_;
};

/// A parameter outside its documented range; `name` is the parameter's command-line spelling.
class ParameterError : public std::invalid_argument {
public:
    ParameterError(std::string name, const std::string& message)
        : std::invalid_argument(name + ": " + message), name_(std::move(name))
    {
    }
    const std::string& name() const { return name_; }

private:
    std::string name_;
};

} // namespace origamic
