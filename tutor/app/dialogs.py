"""The window's file dialogs: the system's own where there is one, else a typed path.

The system dialog is imgui-bundle's portable-file-dialogs (zenity, kdialog... on
Linux; the native one on Windows and macOS); it runs beside the window and is
polled once a frame.  Where there is none (Xvfb with no zenity, or
``TUTOR_NO_NATIVE_DIALOG`` set), a modal asks for the path, with the folder shown
in full and a default file name.  Either way a dialog starts in the scene's
folder (the working directory for a preset or a new scene), and a relative name
means that folder.
"""

from __future__ import annotations

import os
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path

from imgui_bundle import imgui

from ..i18n import N_, _
from .state import UiState

_LINUX_BACKENDS = ("zenity", "matedialog", "qarma", "kdialog")


@dataclass(frozen=True)
class Kind:
    """One file dialog: its modal's title, the button, the request it makes, the file type (the
    title, the button and the filters' descriptions in English, marked for the catalog: shown with
    ``_()``; the title in English is the modal's imgui id)."""

    title: str
    button: str
    command: str
    ext: str  # "" for open (any scene file)
    filters: tuple[str, ...]


OPEN = Kind(N_("Open scene"), N_("Open"), "open", "", (N_("Scene files (.toml)"), "*.toml",
            N_("GLUT programs (.c, .cpp)"), "*.c *.cpp *.cc *.cxx", N_("All files"), "*"))
SAVE_AS = Kind(N_("Save scene as"), N_("Save"), "save", ".toml", (N_("Scene files (.toml)"), "*.toml"))
EXPORT = Kind(N_("Export C program"), N_("Export"), "export_c", ".c", (N_("C programs (.c)"), "*.c"))
PNG = Kind(N_("Save screen view as PNG"), N_("Save"), "png", ".png", (N_("PNG images (.png)"), "*.png"))
IMPORT = Kind(N_("Import model"), N_("Import"), "import_model", ".obj", (N_("Wavefront OBJ models (.obj)"), "*.obj",
                                                                        N_("All files"), "*"))
KINDS = {k.title: k for k in (OPEN, SAVE_AS, EXPORT, PNG, IMPORT)}
OPENERS = (OPEN, IMPORT)  # the dialogs that pick an existing file


def modal_title(kind: Kind) -> str:
    """The typed-path modal's title in the current language; its imgui id stays the English title."""
    return f"{_(kind.title)}###{kind.title}"


def native_available() -> bool:
    """Whether portable-file-dialogs has a dialog program to run here."""
    if os.environ.get("TUTOR_NO_NATIVE_DIALOG"):
        return False
    if sys.platform in ("win32", "darwin"):
        return True
    return any(shutil.which(b) for b in _LINUX_BACKENDS)


def start_folder(doc_path: str | None) -> str:
    """The scene file's folder, or the working directory (a preset, a new scene)."""
    if doc_path and os.path.isfile(doc_path):
        return os.path.dirname(os.path.abspath(doc_path))
    return os.getcwd()


def default_name(doc_path: str | None, ext: str) -> str:
    """``hw5.c`` for the scene ``hw5.toml`` or the preset ``hw5``; ``scene.c`` for none."""
    if not ext:
        return ""
    stem = Path(doc_path).stem if doc_path else ""
    return (stem or "scene") + ext


def resolve(folder: str, name: str) -> str:
    """The full path a typed name means: relative to the folder shown ("~" is the home)."""
    return os.path.normpath(os.path.join(folder, os.path.expanduser(name.strip())))


def start(kind: Kind, ui: UiState) -> None:
    """Open the dialog ``kind``: the system's (polled by :func:`poll`) or the typed-path modal."""
    folder = start_folder(ui.doc_path)
    name = "" if kind in OPENERS else default_name(ui.doc_path, kind.ext)
    if native_available():
        try:
            from imgui_bundle import portable_file_dialogs as pfd

            path = os.path.join(folder, name) if name else folder + os.sep
            filters = [f if f.startswith("*") else _(f) for f in kind.filters]  # "*.toml" patterns as they are
            if kind in OPENERS:
                ui.native_dialog = (kind, pfd.open_file(_(kind.title), path, filters))
            else:
                ui.native_dialog = (kind, pfd.save_file(_(kind.title), path, filters))
            return
        except Exception as e:  # the dialog program failed to start: type the path instead
            ui.status = _("no system file dialog ({error}); type the path").format(error=e)
    ui.dialog_folder, ui.dialog_name = folder, name
    imgui.open_popup(modal_title(kind))


def poll(ui: UiState) -> None:
    """Turn a finished system dialog into its request (nothing when it was cancelled)."""
    if ui.native_dialog is None:
        return
    kind, dlg = ui.native_dialog
    if not dlg.ready(0):
        return
    ui.native_dialog = None
    result = dlg.result()
    path = (result[0] if result else "") if isinstance(result, list) else result
    if path:
        ui.request(kind.command, path)


def _folder_entries(folder: str, ext: str) -> list[str]:
    """The folder's subfolders (with a trailing /) and its files of the kind, sorted; [] if unreadable."""
    try:
        entries = sorted(os.scandir(folder), key=lambda e: e.name.lower())
    except OSError:
        return []
    dirs = [e.name + "/" for e in entries if e.is_dir() and not e.name.startswith(".")]
    shown = (ext,) if ext else (".toml", ".c", ".cpp", ".cc", ".cxx")  # Open reads scenes and GLUT programs
    files = [e.name for e in entries if e.is_file() and e.name.endswith(shown)]
    return dirs + files


def typed(kind: Kind, ui: UiState) -> None:
    """The typed-path modal: the folder in full, its files to pick from, a name (with a default)."""
    if not imgui.begin_popup_modal(modal_title(kind), None, imgui.WindowFlags_.always_auto_resize)[0]:
        return
    em = imgui.get_font_size()
    imgui.text(_("Folder:"))
    imgui.same_line()
    imgui.text_unformatted(ui.dialog_folder)
    if imgui.begin_list_box("##entries", imgui.ImVec2(em * 32, em * 9)):
        if imgui.selectable("../", False)[0]:
            ui.dialog_folder = os.path.dirname(ui.dialog_folder.rstrip(os.sep)) or os.sep
        for entry in _folder_entries(ui.dialog_folder, kind.ext):
            if imgui.selectable(entry, entry == ui.dialog_name)[0]:
                if entry.endswith("/"):
                    ui.dialog_folder = os.path.join(ui.dialog_folder, entry[:-1])
                else:
                    ui.dialog_name = entry
        imgui.end_list_box()
    imgui.text(_("File (or, to open, a preset name):") if kind is OPEN else _("File:"))
    imgui.set_next_item_width(em * 32)
    if imgui.is_window_appearing():
        imgui.set_keyboard_focus_here()
    enter, ui.dialog_name = imgui.input_text("##name", ui.dialog_name, imgui.InputTextFlags_.enter_returns_true)
    name = ui.dialog_name.strip()
    preset = kind is OPEN and name and os.sep not in name and not os.path.exists(resolve(ui.dialog_folder, name))
    target = name if preset else resolve(ui.dialog_folder, name) if name else ""
    imgui.text_colored(imgui.ImVec4(0.7, 0.7, 0.7, 1.0), f"-> {target}" if target else _("(type a name)"))
    if (imgui.button(_(kind.button)) or enter) and target:
        ui.request(kind.command, target)
        imgui.close_current_popup()
    imgui.same_line()
    if imgui.button(_("Cancel")) or imgui.is_key_pressed(imgui.Key.escape):
        imgui.close_current_popup()
    imgui.end_popup()
