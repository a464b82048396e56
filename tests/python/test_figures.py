# tptdg.render and tptdg.figure: the same bytes as `tptdg-figure render`.
import pytest

import tptdg
from conftest import SOURCE_DIR, SPACE_EXAMPLES, run_cli

CIRCLE = str(SOURCE_DIR / "examples" / "circle.yaml")
TEAM = str(SOURCE_DIR / "examples" / "team-3v2.yaml")


@pytest.mark.parametrize("extension", ["png", "svg"])
@pytest.mark.parametrize("scenario", [CIRCLE, TEAM, *SPACE_EXAMPLES])  # a 3-D one is drawn in space
def test_render_writes_the_cli_figure(tmp_path, extension, scenario):
    ours, theirs = tmp_path / f"ours.{extension}", tmp_path / f"cli.{extension}"
    tptdg.render(tptdg.load_scenario(scenario), ours, style="web")
    code, _, err = run_cli("render", scenario, "--style", "web", "-o", theirs)
    assert code == 0, err
    assert ours.read_bytes() == theirs.read_bytes()


def test_figure_shows_itself_as_png_and_svg(tmp_path):
    f = tptdg.figure(tptdg.load_scenario(CIRCLE))
    png = f._repr_png_()
    assert png.startswith(b"\x89PNG\r\n\x1a\n")
    svg = f._repr_svg_()
    assert isinstance(svg, str) and "<svg" in svg
    tptdg.render(f.scenario, tmp_path / "same.png")
    assert (tmp_path / "same.png").read_bytes() == png
    assert f.to_bytes("pdf").startswith(b"%PDF")


def test_bad_figure_arguments_raise(tmp_path):
    sc = tptdg.load_scenario(CIRCLE)
    with pytest.raises(tptdg.Error, match="style"):
        tptdg.render(sc, tmp_path / "x.png", style="no-such-style")
    with pytest.raises(tptdg.Error):
        tptdg.render(sc, tmp_path / "x.bmp")
    with pytest.raises(tptdg.Error, match="format"):
        tptdg.figure(sc).to_bytes("bmp")
    assert not list(tmp_path.iterdir())
