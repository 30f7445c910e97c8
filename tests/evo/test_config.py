import tomllib

import pytest
from evobt.evo.config import ConfigError, apply_override, defaults, load_config, resolve, to_toml


def test_unknown_key_is_named_with_the_closest_valid_key(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text("[population]\nsise = 10\n")
    with pytest.raises(ConfigError, match=r"c\.toml.*'population\.sise'.*'size'"):
        load_config(f)


@pytest.mark.parametrize(
    ("raw", "message"),
    [
        ({"population": {"size": "ten"}}, r"'population.size' = 'ten': expected an integer"),
        ({"seed": -1}, r"'seed' = -1: expected an integer >= 0"),
        ({"variation": {"crossover_prob": 1.5}}, r"crossover_prob' = 1.5: expected a number"),
        ({"evaluation": {"backend": "ray"}}, r"'evaluation.backend' = 'ray'"),
        ({"population": {"keep_planned": 1}}, r"keep_planned' = 1: expected true or false"),
        ({"population": 3}, r"'population' must be a table"),
    ],
)
def test_wrong_types_and_impossible_values_name_key_value_and_expectation(raw, message):
    with pytest.raises(ConfigError, match=message):
        resolve(raw)


def test_inconsistent_values_are_explained():
    with pytest.raises(ConfigError, match="elites = 8 must be smaller than population.size"):
        resolve({"population": {"size": 8}, "selection": {"elites": 8}})
    with pytest.raises(ConfigError, match="multiple of 4"):
        resolve({"population": {"size": 10}, "selection": {"mode": "nsga2"}})


def test_set_overrides_any_key_with_toml_values():
    cfg = defaults()
    apply_override(cfg, "population.size=60")
    apply_override(cfg, "env.scenario=battery")
    apply_override(cfg, "variation.mutation_weights.hoist=0.5")
    assert cfg["population"]["size"] == 60
    assert cfg["env"]["scenario"] == "battery"
    assert cfg["variation"]["mutation_weights"]["hoist"] == 0.5
    with pytest.raises(ConfigError, match="expected key=value"):
        apply_override(cfg, "population.size")


@pytest.mark.parametrize(
    "table",
    ["variation.mutation_weights={uniform=3}", 'selection={mode="nsga2"}', "population={size=8}"],
)
def test_an_inline_table_given_with_set_merges_as_the_same_table_in_the_file_does(tmp_path, table):
    key, _, value = table.partition("=")
    f = tmp_path / "c.toml"
    f.write_text('name = "x"\n')
    g = tmp_path / "g.toml"
    *parents, last = key.split(".")
    g.write_text(
        f'name = "x"\n[{".".join(parents)}]\n{last} = {value}\n'
        if parents
        else f'name = "x"\n{key} = {value}\n'
    )
    assert load_config(f, [table]) == load_config(g) != load_config(f)
    with pytest.raises(ConfigError, match="with --set.*'population.sise'"):
        load_config(f, ["population={sise=8}"])


def test_override_is_validated_like_the_file(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text("seed = 1\n")
    with pytest.raises(ConfigError, match="with --set.*'population.size' = 'big'"):
        load_config(f, ["population.size=big"])


def test_resolved_config_round_trips_through_toml():
    cfg = resolve({"env": {"name": "fetch", "scenario": "battery", "weights": {"success": 2.0}}})
    assert resolve(tomllib.loads(to_toml(cfg))) == cfg


def test_invalid_toml_names_the_file(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text("seed = = 1\n")
    with pytest.raises(ConfigError, match=r"bad\.toml: invalid TOML.*line 1"):
        load_config(f)


def test_run_name_defaults_to_the_config_file_name(tmp_path):
    f = tmp_path / "my_study.toml"
    f.write_text("")
    assert load_config(f)["name"] == "my_study"


@pytest.mark.parametrize("value", ["nan", "inf", "-inf"])
def test_non_finite_numbers_are_rejected(value):
    cfg = defaults()
    apply_override(cfg, f"selection.parsimony={value}")
    with pytest.raises(ConfigError, match=r"'selection.parsimony' = .*expected a number >= 0"):
        resolve(cfg)


@pytest.mark.parametrize("name", ["../../x", "a/b", " spaced"])
def test_run_name_cannot_leave_the_results_folder(name):
    with pytest.raises(ConfigError, match="key 'name'"):
        resolve({"name": name})


def test_min_depth_that_cannot_fit_the_size_limit_is_rejected():
    with pytest.raises(ConfigError, match="init_min_depth = 5 cannot fit"):
        resolve(
            {"population": {"init_min_depth": 5, "init_max_depth": 6}, "variation": {"max_size": 3}}
        )


def test_every_shipped_experiment_config_loads_and_builds_its_environment(monkeypatch):
    from pathlib import Path

    # experiments/delivery.toml names experiments/delivery_env.py, which docs/envs.md runs
    # with PYTHONPATH=experiments
    monkeypatch.syspath_prepend(str(Path(__file__).parents[2] / "experiments"))

    from evobt.evo.engine import Evolution

    configs = sorted((Path(__file__).parents[2] / "experiments").glob("*.toml"))
    assert len(configs) >= 10
    root = Path(__file__).parents[2]
    import os

    cwd = os.getcwd()
    os.chdir(root)  # seed tree paths are relative to the repository root
    try:
        for path in configs:
            Evolution(load_config(path), root / "unused")  # raises on any bad key or option
    finally:
        os.chdir(cwd)


def test_typed_config_mirrors_the_resolved_dict_and_is_read_only():
    import dataclasses

    from evobt.evo.config import SCHEMA, typed

    cfg = load_config("experiments/fetch_battery_seeded.toml", ["population.size=32"])
    conf = typed(cfg)
    assert conf.population.size == 32 and conf.variation.max_size == 40
    assert conf.env.name == "fetch" and dict(conf.env.options) == {"scenario": "battery"}
    assert conf.population.seed_trees == ("plan",)
    assert [f.name for f in dataclasses.fields(conf.selection)] == list(SCHEMA["selection"])
    assert (
        dataclasses.asdict(conf.variation.mutation_weights) == cfg["variation"]["mutation_weights"]
    )
    with pytest.raises(dataclasses.FrozenInstanceError):
        conf.population.size = 8


def test_set_env_as_an_inline_table_replaces_the_environment_and_its_options(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('name = "x"\n[env]\nname = "fetch"\nscenario = "battery"\n')
    cfg = load_config(f, ['env={name="platformer", difficulty=3}'])
    assert cfg["env"] == {"name": "platformer", "difficulty": 3}
    assert load_config(f, ["env.scenario=basic"])["env"] == {"name": "fetch", "scenario": "basic"}
