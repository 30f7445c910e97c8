from evobt import bt


def test_parse_to_text_round_trip_of_lecture_fallback():
    text = "(? (-> peel_banana eat_banana) eat_sandwich eat_apple)"
    assert bt.to_text(bt.parse(text)) == text
