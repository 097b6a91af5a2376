#pragma once
// Every QSettings key of the studio, named once (organisation "Origamic", application "Origamic Studio").

namespace origamic::ui::settings {

inline constexpr char windowGeometry[] = "window/geometry";      ///< QMainWindow::saveGeometry()
inline constexpr char windowState[] = "window/state";            ///< QMainWindow::saveState(): docks and toolbars
inline constexpr char recentFiles[] = "files/recent";            ///< QStringList, newest first
inline constexpr char lastDirectory[] = "files/lastDirectory";   ///< Where the last file dialog ended
inline constexpr char autosaveSeconds[] = "autosave/intervalSeconds";  ///< 0 turns autosave off
inline constexpr char language[] = "ui/language";                ///< "", "en", "zh_CN" or "zh_TW"; "" = system
inline constexpr char paperSize[] = "export/paper";              ///< "A4", "Letter" or "A5"
inline constexpr char lengthUnit[] = "ui/lengthUnit";            ///< "mm", "in" or "system" (the locale's)
inline constexpr char welcomeDismissed[] = "ui/welcomeDismissed";  ///< true once the first-run card is put away

inline constexpr int recentFilesMax = 10;
inline constexpr int autosaveDefaultSeconds = 60;

} // namespace origamic::ui::settings
