#pragma once
// The studio's side of `.oaproj` projects (core/project does the format): a document to a project
// and back.

#include "document/StudioDocument.h"

namespace origamic::ui {

/// Writes the document as a project, atomically. Throws std::runtime_error naming the file.
void saveDocument(StudioDocument& doc, const QString& path);
/// Reads a project into a new model list and parameters, then resets the document with them.
/// Throws InputError (file, element, what is wrong) and leaves the document untouched on failure.
void loadDocument(StudioDocument& doc, const QString& path);

} // namespace origamic::ui
