"""The colour checks: WCAG contrast, colour-blindness simulation and CIEDE2000."""

from __future__ import annotations

import pytest

from guikit.accessibility.colour import (
    AA_TEXT,
    contrast_ratio,
    delta_e,
    delta_e_lab,
    distinct_for_all,
    rgba,
    simulate,
)


def test_contrast_ratios_match_wcag():
    assert contrast_ratio("#ffffff", "#000000") == pytest.approx(21.0)
    assert contrast_ratio("#000000", "#ffffff") == pytest.approx(21.0)
    assert contrast_ratio("#777777", "#777777") == pytest.approx(1.0)
    # #767676 is the lightest grey that passes AA on white; #777777 just fails.
    assert contrast_ratio("#767676", "#ffffff") == pytest.approx(4.54, abs=0.01)
    assert contrast_ratio("#777777", "#ffffff") < AA_TEXT < contrast_ratio("#767676", "#fff"
                                                                            "fff")
    # Half-transparent white text over black blends to a mid grey first.
    assert contrast_ratio("#ffffff80", "#000000") == pytest.approx(
        contrast_ratio("#808080", "#000000"), rel=0.01)


@pytest.mark.parametrize(("lab1", "lab2", "expected"), [
    # Sharma, Wu and Dalal (2005), table 1: pairs 1, 7, 17 and 25.
    ((50.0, 2.6772, -79.7751), (50.0, 0.0, -82.7485), 2.0425),
    ((50.0, 0.0, 0.0), (50.0, -1.0, 2.0), 2.3669),
    ((50.0, 2.5, 0.0), (73.0, 25.0, -18.0), 27.1492),
    ((60.2574, -34.0099, 36.2677), (60.4626, -34.1751, 39.4387), 1.2644),
])
def test_ciede2000_matches_the_published_test_data(lab1, lab2, expected):
    assert delta_e_lab(lab1, lab2) == pytest.approx(expected, abs=1e-4)


def test_simulated_colour_blindness_merges_red_and_green_but_not_blue_and_orange():
    red, green = "#d62728", "#2ca02c"
    assert delta_e(red, green) > 60
    for kind in ("protanopia", "deuteranopia"):
        assert delta_e(simulate(red, kind), simulate(green, kind)) < 25
    # Okabe and Ito's blue and orange stay far apart for every deficiency.
    assert distinct_for_all("#0072b2", "#e69f00") > 40
    assert simulate("#ffffff", "deuteranopia") == pytest.approx((1.0, 1.0, 1.0), abs=0.01)


def test_bad_colours_are_named():
    with pytest.raises(ValueError, match="'#12345'"):
        rgba("#12345")
    with pytest.raises(ValueError, match="unknown colour vision deficiency 'tetrachromacy'"):
        simulate("#ffffff", "tetrachromacy")


def test_the_theme_check_finds_every_text_colour_and_its_failing_pairs(tmp_path):
    from pathlib import Path

    from guikit.accessibility.theme_contrast import (
        contrast_report,
        failures,
        unlisted_text_keys,
    )

    default = Path(__file__).resolve().parents[2] / "guikit/data/themes/default.toml"
    assert unlisted_text_keys(default) == []  # every text colour of the theme is checked
    pairs = contrast_report(default, strict=False)
    assert len(pairs) > 30
    good = tmp_path / "good.toml"
    good.write_text('[theme]\nbackground = "#000000"\ntext = "#ffffff"\n'
                    '[label]\ncolor = "@text"\ncaption_color = "#777777"\n'
                    '[tooltip]\ntext = "#777777"\nfill = "#707070"\n')
    report = contrast_report(good, strict=False)
    assert [str(pair) for pair in failures(report)] == [
        "tooltip.text on tooltip.fill: 1.11:1 (needs 4.5:1)"]
    assert unlisted_text_keys(good) == ["label.caption_color"]
    with pytest.raises(ValueError, match=r"the theme lacks theme\.text_bright"):
        contrast_report(good)
