# The PrairieLearn external grader's image: Ubuntu 22.04 (the base Gradescope's autograders use too)
# with the grader built and the harness ready, in /opt/asst4-grader, readable by root only. Build it
# from the unpacked `make autograder FORMAT=prairielearn` zip and push it (grading/instructor/grading.md):
#   docker build -t COURSE/asst4-grader . && docker push COURSE/asst4-grader
# The question's info.json names it, with the entrypoint
# /opt/asst4-grader/asst4/grading/services/run_prairielearn.
FROM ubuntu:22.04
COPY . /tmp/asst4-autograder
RUN apt-get update && sh /tmp/asst4-autograder/setup.sh && rm -rf /tmp/asst4-autograder /var/lib/apt/lists/*
