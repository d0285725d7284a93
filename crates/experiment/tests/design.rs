//! The design of the sweep, the verdict rules and Appendix B.

use experiment::analysis::Verdict;
use experiment::sweep::conditions;
use sim::PlantKind;

#[test]
fn sixty_distinct_conditions_per_plant() {
    for plant in [PlantKind::Ideal, PlantKind::Hardware] {
        let c = conditions(plant, 3);
        assert_eq!(c.len(), 60);
        let labels: std::collections::HashSet<String> = c.iter().map(|x| x.label()).collect();
        assert_eq!(labels.len(), 60);
        assert!(c.iter().all(|x| x.plant == plant && x.seed == 3));
        assert_eq!(c.iter().filter(|x| x.constrained).count(), 30);
    }
}

#[test]
fn verdicts_follow_the_parts_of_the_rule() {
    assert_eq!(Verdict::from_parts(&[true, true]), Verdict::Holds);
    assert_eq!(Verdict::from_parts(&[true, false]), Verdict::Partly);
    assert_eq!(Verdict::from_parts(&[false, false]), Verdict::DoesNotHold);
    assert_eq!(Verdict::from_parts(&[]), Verdict::Undetermined);
}

#[test]
fn appendix_b_a_zero_dimensional_nullspace_costs_x_accuracy() {
    let runs = experiment::appendix_b::run(experiment::appendix_b::Q0_DEG);
    assert_eq!(runs[0].nullspace, "0D");
    // Superposition with no nullspace: the joint spring pulls the tip off x₀ = 0.75 m.
    assert!(
        runs[0].rmse_x > 2.0 * runs[1].rmse_x,
        "0D {} vs 1D {}",
        runs[0].rmse_x,
        runs[1].rmse_x
    );
    assert!(runs[1].rmse_x > 0.0 && runs[0].rmse_x < 0.2);
    assert!(runs.iter().all(|r| r.path.len() > 600));
}
