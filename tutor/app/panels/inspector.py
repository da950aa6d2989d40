"""'Why this color': the lighting equation's terms at the point clicked in the screen view."""

from __future__ import annotations

from imgui_bundle import imgui

from ...i18n import _
from ...scene import Scene
from ..state import Edit, UiState
from .widgets import DIM


def _swatch(label: str, rgba) -> None:
    r, g, b, a = (min(max(float(v), 0.0), 1.0) for v in rgba)
    imgui.color_button(f"##sw{label}", imgui.ImVec4(r, g, b, 1.0), imgui.ColorEditFlags_.no_tooltip,
                       imgui.ImVec2(imgui.get_text_line_height(), imgui.get_text_line_height()))


def show(scene: Scene, ui: UiState) -> list[Edit]:
    ins = getattr(ui, "inspection", None)
    if ui.pick is None or ins is None:
        imgui.text_wrapped(_("Click a point of the object in the screen-space view to see how OpenGL computes its "
                             "color: emission + global ambient + for each light attenuation x spot x "
                             "(ambient + diffuse + specular)."))
        return []
    p = ui.pick
    imgui.text(f"objects[{p.object_index}] ({scene.objects[p.object_index].shape if p.object_index < len(scene.objects) else '?'}), "
               + (_("front face") if p.front_facing else _("back face")))
    imgui.text_colored(DIM, _("object-space point") + " " + ", ".join(f"{v:.3f}" for v in p.position))
    imgui.text_colored(DIM, _("normal") + " " + ", ".join(f"{v:.3f}" for v in p.normal))
    ui.inspector_rows = []
    flags = (imgui.TableFlags_.borders_inner_h | imgui.TableFlags_.borders_inner_v | imgui.TableFlags_.row_bg
             | imgui.TableFlags_.sizing_fixed_fit | imgui.TableFlags_.resizable)
    if imgui.begin_table("terms", 6, flags):
        for h in (_("term"), "", "R", "G", "B"):
            imgui.table_setup_column(h)
        imgui.table_setup_column(_("how"), imgui.TableColumnFlags_.width_stretch)
        imgui.table_headers_row()
        for label, rgba, extra in ins["rows"]:
            imgui.table_next_row()
            imgui.table_next_column()
            imgui.text_unformatted(_(label))
            imgui.table_next_column()
            if rgba is not None:
                _swatch(label, rgba)
                for v in rgba[:3]:
                    imgui.table_next_column()
                    imgui.text(f"{v:.4f}")
                imgui.table_next_column()
                imgui.push_text_wrap_pos(0.0)  # "how" wraps in its column, never cut at the table's edge
                imgui.text_colored(DIM, extra)
                imgui.pop_text_wrap_pos()
            else:
                imgui.table_next_column()
                imgui.table_next_column()
                imgui.table_next_column()
                imgui.table_next_column()
                imgui.push_text_wrap_pos(0.0)
                imgui.text_unformatted(extra)
                imgui.pop_text_wrap_pos()
            ui.inspector_rows.append((label, rgba, extra))
        imgui.table_next_row()
        imgui.table_next_column()
        imgui.text(_("total (clamped)"))
        imgui.table_next_column()
        _swatch("total", ins["total"])
        for v in ins["total"][:3]:
            imgui.table_next_column()
            imgui.text(f"{v:.4f}")
        imgui.table_next_column()
        imgui.text_colored(DIM, f"{_('alpha')} {ins['total'][3]:.3f}")
        imgui.end_table()
    if imgui.small_button(_("clear pick") + "###clearpick"):
        ui.pick = None
    return []
