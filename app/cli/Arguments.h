#pragma once
// Command-line parsing shared by the origamic subcommands: each value is checked where it is read,
// so a bad argument is reported with its option name and exit code 2.

#include "common/Card.h"
#include "common/Geometry.h"
#include "mesh/Placement.h"
#include "shape/Shape.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <filesystem>
#include <optional>
#include <stdexcept>

namespace origamic::cli {

/// A bad command line; main prints it with the usage hint and exits 2.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const QString& message) : std::runtime_error(message.toStdString()), message_(message) {}
    const QString& message() const { return message_; }

private:
    QString message_;
};

/// Walks argv once; options may be given as "--name value" or "--name=value".
class Arguments {
    Q_DECLARE_TR_FUNCTIONS(Arguments)
public:
    explicit Arguments(QStringList args) : args_(std::move(args)) {}

    bool atEnd() const { return pos_ >= args_.size(); }
    /// The next token; sets `isOption` when it starts with "--" and splits off an "=value".
    QString next(bool& isOption);
    /// The value of the option just read; UsageError when it is missing.
    QString value(const QString& option);
    /// Puts `tokens` next in line, read before the rest (--from-suggestion's parameters).
    void insertNext(const QStringList& tokens);

    static double parseNumber(const QString& option, const QString& text, double min, double max);
    static int parseInteger(const QString& option, const QString& text, int min, int max);
    static Vec3 parseVec3(const QString& option, const QString& text);
    static Orientation parseOrientation(const QString& option, const QString& text);
    /// "WxH" in millimetres.
    static void parseCardSize(const QString& option, const QString& text, CardSpec& card);
    /// "X,Y": one card point in mm.
    static Vec2 parsePoint(const QString& option, const QString& text);
    /// "X,Y+X,Y[+...]" card points in mm; several groups separated by ';'.
    static std::vector<MergeGroup> parseMerges(const QString& option, const QString& text);
    /// UsageError naming `option` when `path` cannot take a file written at the end of the run: a
    /// folder, in a folder that is missing or not writable, or the model itself. Checked before the
    /// run, so a mistyped folder costs no seconds of work and an existing model is never overwritten.
    static void checkOutputFile(const QString& option, const std::filesystem::path& path, const std::filesystem::path& model);
    /// UsageError naming `option` when `folder` cannot be made or written: a file, or below a file or
    /// an unwritable folder (checked before the run: it is made only once there is something to write).
    static void checkOutputFolder(const QString& option, const std::filesystem::path& folder);

private:
    QStringList args_;
    qsizetype pos_ = 0;
    std::optional<QString> pendingValue_;
};

} // namespace origamic::cli
