#include "cli/Arguments.h"

#include "common/CardPresets.h"

#include <QFileInfo>

#include <cmath>
#include <system_error>

namespace origamic::cli {

QString Arguments::next(bool& isOption)
{
    if (pendingValue_)
        throw UsageError(tr("unexpected value \"%1\"").arg(*pendingValue_));
    QString token = args_.at(pos_++);
    isOption = token.startsWith(QLatin1String("--")) && token.size() > 2;
    if (isOption) {
        const auto eq = token.indexOf(QLatin1Char('='));
        if (eq > 0) {
            pendingValue_ = token.mid(eq + 1);
            token = token.left(eq);
        }
    }
    return token;
}

QString Arguments::value(const QString& option)
{
    if (pendingValue_) {
        QString v = *pendingValue_;
        pendingValue_.reset();
        return v;
    }
    if (atEnd())
        throw UsageError(tr("%1 needs a value").arg(option));
    return args_.at(pos_++);
}

void Arguments::insertNext(const QStringList& tokens)
{
    for (qsizetype i = 0; i < tokens.size(); ++i) args_.insert(pos_ + i, tokens[i]);
}

double Arguments::parseNumber(const QString& option, const QString& text, double min, double max)
{
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw UsageError(tr("%1: \"%2\" is not a number").arg(option, text));
    if (v < min || v > max)
        throw UsageError(tr("%1: %2 is outside [%3, %4]").arg(option, text).arg(min).arg(max));
    return v;
}

int Arguments::parseInteger(const QString& option, const QString& text, int min, int max)
{
    bool ok = false;
    const int v = text.trimmed().toInt(&ok);
    if (!ok)
        throw UsageError(tr("%1: \"%2\" is not a whole number").arg(option, text));
    if (v < min || v > max)
        throw UsageError(tr("%1: %2 is outside [%3, %4]").arg(option, text).arg(min).arg(max));
    return v;
}

Vec3 Arguments::parseVec3(const QString& option, const QString& text)
{
    const QStringList parts = text.split(QLatin1Char(','));
    if (parts.size() != 3)
        throw UsageError(tr("%1: expected three numbers X,Y,Z, got \"%2\"").arg(option, text));
    const double big = 1e6;
    return {parseNumber(option, parts[0], -big, big), parseNumber(option, parts[1], -big, big),
            parseNumber(option, parts[2], -big, big)};
}

Orientation Arguments::parseOrientation(const QString& option, const QString& text)
{
    const QStringList parts = text.split(QLatin1Char(','));
    if (parts.size() != 2)
        throw UsageError(tr("%1: expected UP,FRONT such as +y,+z, got \"%2\"").arg(option, text));
    const auto up = parseAxis(parts[0].trimmed().toStdString());
    const auto front = parseAxis(parts[1].trimmed().toStdString());
    if (!up || !front)
        throw UsageError(tr("%1: axes are +x, -x, +y, -y, +z or -z, got \"%2\"").arg(option, text));
    Orientation o{*up, *front};
    if (!o.valid())
        throw UsageError(tr("%1: the up and front axes must be perpendicular, got \"%2\"").arg(option, text));
    return o;
}

void Arguments::parseCardSize(const QString& option, const QString& text, CardSpec& card)
{
    if (const auto preset = cardPreset(text.toLower().toStdString())) {
        card.widthMm = preset->widthMm;
        card.heightMm = preset->heightMm;
        return;
    }
    const QStringList parts = text.toLower().split(QLatin1Char('x'));
    if (parts.size() != 2)
        throw UsageError(tr("%1: expected WIDTHxHEIGHT in millimetres such as 150x200, got \"%2\"").arg(option, text));
    card.widthMm = parseNumber(option, parts[0], 20, 2000);
    card.heightMm = parseNumber(option, parts[1], 20, 2000);
}

Vec2 Arguments::parsePoint(const QString& option, const QString& text)
{
    const QStringList xy = text.split(QLatin1Char(','));
    if (xy.size() != 2)
        throw UsageError(tr("%1: a point is X,Y in card millimetres, got \"%2\"").arg(option, text));
    return {parseNumber(option, xy[0], -1e4, 1e4), parseNumber(option, xy[1], -1e4, 1e4)};
}

std::vector<MergeGroup> Arguments::parseMerges(const QString& option, const QString& text)
{
    std::vector<MergeGroup> groups;
    for (const QString& groupText : text.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        MergeGroup group;
        for (const QString& pointText : groupText.split(QLatin1Char('+'), Qt::SkipEmptyParts))
            group.push_back(parsePoint(option, pointText));
        if (group.size() < 2)
            throw UsageError(tr("%1: a merge joins at least two points, \"%2\" has one").arg(option, groupText));
        groups.push_back(std::move(group));
    }
    return groups;
}

void Arguments::checkOutputFile(const QString& option, const std::filesystem::path& path, const std::filesystem::path& model)
{
    namespace fs = std::filesystem;
    const QString name = QString::fromStdString(path.string());
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw UsageError(tr("%1: %2 is a folder, not a file").arg(option, name));
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    const QString folderName = QString::fromStdString(folder.string());
    if (!fs::is_directory(folder, ec)) throw UsageError(tr("%1: the folder %2 does not exist").arg(option, folderName));
    if (!QFileInfo(folderName).isWritable()) throw UsageError(tr("%1: the folder %2 is not writable").arg(option, folderName));
    if (!model.empty() && fs::exists(path, ec) && fs::equivalent(path, model, ec))
        throw UsageError(tr("%1: %2 is the model itself; writing there would destroy it").arg(option, name));
}

void Arguments::checkOutputFolder(const QString& option, const std::filesystem::path& folder)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    // The nearest part of the path that exists decides: it must be a folder this user may write in.
    fs::path existing = fs::absolute(folder, ec).lexically_normal();
    while (!existing.empty() && !fs::exists(existing, ec) && existing.has_parent_path() && existing.parent_path() != existing)
        existing = existing.parent_path();
    const QString name = QString::fromStdString(existing.string());
    if (!fs::is_directory(existing, ec))
        throw UsageError(tr("%1: %2 is a file, not a folder").arg(option, name));
    if (!QFileInfo(name).isWritable()) throw UsageError(tr("%1: the folder %2 is not writable").arg(option, name));
}

} // namespace origamic::cli
