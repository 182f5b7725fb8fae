# The instructor's targets (included by the top Makefile where grading/instructor/ is there; a
# starter has none): make starter, grade, grade-all, autograder (grading/instructor/README.md).
.PHONY: starter grade grade-all autograder
REPORT ?= out/grade/$(notdir $(patsubst %/,%,$(SUBMISSION)))
REPORTS ?= reports
FORMAT ?= gradescope

starter: grader
	@test -n "$(OUT)" || { echo "usage: make starter OUT=DIR"; exit 2; }
	grading/instructor/make-starter.sh . "$(OUT)" "$(BUILD)"

grade: grader
	@test -n "$(SUBMISSION)" || { echo "usage: make grade SUBMISSION=DIR [REPORT=DIR]"; exit 2; }
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-sandbox
	grading/pipeline/grade.sh . "$(BUILD)" "$(SUBMISSION)" "$(REPORT)"

# Every folder of SUBMISSIONS into REPORTS/NAME/, with REPORTS/scores.csv; folders graded before
# whose files did not change are not graded again (grading/instructor/grading.md).
grade-all: grader
	@test -n "$(SUBMISSIONS)" || { echo "usage: make grade-all SUBMISSIONS=DIR [REPORTS=DIR]"; exit 2; }
	@scripts/install-deps.sh autograder
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-sandbox
	grading/services/grade-all.sh . "$(BUILD)" "$(SUBMISSIONS)" "$(REPORTS)"

# The grader packed for a grading service: FORMAT=gradescope (default) or prairielearn. Needs git,
# tar and zip (scripts/install-deps.sh packer).
autograder:
	@test -n "$(OUT)" || { echo "usage: make autograder OUT=autograder.zip [FORMAT=gradescope|prairielearn]"; exit 2; }
	@scripts/install-deps.sh packer
	grading/services/make-autograder.sh . "$(OUT)" "$(FORMAT)"
