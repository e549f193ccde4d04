// SPDX-License-Identifier: MIT
// The explorer's newest-state-wins render queue and its frame cache
// (rotviz/app/explore/render_queue.hpp, frame_cache.hpp), without sockets or GL: a test thread
// plays the render thread.
#include <gtest/gtest.h>

#include <chrono>
#include <future>

#include "rotviz/app/explore/frame_cache.hpp"
#include "rotviz/app/explore/render_queue.hpp"

namespace rotviz::app {
namespace {

ExploreState state(const std::string& client, std::uint64_t seq, const std::string& key = "") {
  ExploreState s;
  s.client = client;
  s.seq = seq;
  s.canonical = key.empty() ? client + "#" + std::to_string(seq) : key;
  return s;
}

FramePtr frame(const std::string& png) { return std::make_shared<const DrawnFrame>(DrawnFrame{png, 1.0, ""}); }

bool answered(const RenderQueue::Ticket& t) { return t.wait_for(std::chrono::seconds(0)) == std::future_status::ready; }

TEST(RenderQueue, ANewerStateOfAClientReplacesItsWaitingOne) {
  RenderQueue q;
  auto first = q.submit(state("a", 1));
  auto other = q.submit(state("b", 1));
  auto second = q.submit(state("a", 2));
  ASSERT_TRUE(first && other && second);
  ASSERT_TRUE(answered(*first));
  EXPECT_EQ(first->get(), nullptr);  // superseded: 409
  EXPECT_FALSE(answered(*second));
  EXPECT_EQ(q.waiting(), 2u);
  EXPECT_EQ(q.superseded(), 1u);
  // The render thread sees them in arrival order of what is left: b#1, then a#2.
  auto job = q.take();
  ASSERT_TRUE(job);
  EXPECT_EQ(job->state.canonical, "b#1");
  job->done.set_value(frame("b"));
  job = q.take();
  ASSERT_TRUE(job);
  EXPECT_EQ(job->state.canonical, "a#2");
  job->done.set_value(frame("a2"));
  EXPECT_EQ(other->get()->png, "b");
  EXPECT_EQ(second->get()->png, "a2");
}

TEST(RenderQueue, AStaleRequestGetsNoTicketAndAnEqualSeqIsNotStale) {
  RenderQueue q;
  ASSERT_TRUE(q.submit(state("a", 5)));
  EXPECT_FALSE(q.submit(state("a", 4)));  // older than the newest seen: 409 without waiting
  EXPECT_EQ(q.superseded(), 1u);
  EXPECT_EQ(q.waiting(), 1u);
  auto again = q.submit(state("a", 5));   // the same state again (a reload) replaces, not dropped
  ASSERT_TRUE(again);
  EXPECT_EQ(q.waiting(), 1u);
}

TEST(RenderQueue, AnonymousRequestsAreNeverSuperseded) {
  RenderQueue q;
  auto one = q.submit(state("", 0, "x"));
  auto two = q.submit(state("", 0, "x"));
  ASSERT_TRUE(one && two);
  EXPECT_FALSE(answered(*one));
  EXPECT_EQ(q.waiting(), 2u);
  EXPECT_EQ(q.superseded(), 0u);
}

TEST(RenderQueue, AFullQueueRefusesButANewerStateStillReplaces) {
  RenderQueue q;
  std::vector<RenderQueue::Ticket> tickets;
  for (std::size_t i = 0; i < RenderQueue::kMaxWaiting; ++i) tickets.push_back(*q.submit(state("c" + std::to_string(i), 1)));
  EXPECT_THROW(q.submit(state("new", 1)), RenderQueue::Full);
  EXPECT_EQ(q.busy(), 1u);
  // A client already waiting frees its own place: its newer state is queued, not refused.
  auto newer = q.submit(state("c0", 2));
  ASSERT_TRUE(newer);
  EXPECT_EQ(tickets[0].get(), nullptr);
  EXPECT_EQ(q.waiting(), RenderQueue::kMaxWaiting);
}

TEST(RenderQueue, StopWakesTheRenderThreadAndRefusesWhatComesAfter) {
  RenderQueue q;
  auto a = q.submit(state("a", 1));
  auto render = std::async(std::launch::async, [&] {
    q.take()->done.set_value(frame("a"));
    return q.take();  // nothing else waits: blocks until stop()
  });
  EXPECT_EQ(a->get()->png, "a");
  EXPECT_EQ(render.wait_for(std::chrono::milliseconds(50)), std::future_status::timeout);
  q.stop();
  EXPECT_EQ(render.get(), nullptr);
  EXPECT_TRUE(q.stopping());
  EXPECT_THROW(q.submit(state("c", 1)), RenderQueue::Stopping);
  EXPECT_EQ(q.take(), nullptr);
}

TEST(RenderQueue, StopAnswersQueuedRequests503) {
  RenderQueue q;  // no render thread: everything submitted waits
  auto a = q.submit(state("a", 1));
  auto b = q.submit(state("b", 1));
  q.stop();
  ASSERT_TRUE(answered(*a) && answered(*b));
  EXPECT_THROW(a->get(), RenderQueue::Stopping);
  EXPECT_THROW(b->get(), RenderQueue::Stopping);
  EXPECT_EQ(q.waiting(), 0u);
  q.stop();  // idempotent
}

TEST(RenderQueue, ARenderErrorReachesTheWaitingConnection) {
  RenderQueue q;
  auto t = q.submit(state("a", 1));
  auto job = q.take();
  job->done.set_exception(std::make_exception_ptr(std::runtime_error("font")));
  EXPECT_THROW(t->get(), std::runtime_error);
}

TEST(RenderQueue, TheClientsRememberedAreBounded) {
  RenderQueue q;
  for (std::size_t i = 0; i <= RenderQueue::kMaxClients; ++i) {
    auto t = q.submit(state("c" + std::to_string(i), 10));
    q.take()->done.set_value(frame("x"));
  }
  // c0's newest seq was forgotten when the table filled: its old seq is drawn, not dropped.
  EXPECT_TRUE(q.submit(state("c0", 1)));
  // The newest clients are remembered: c1024's older seq is stale.
  EXPECT_FALSE(q.submit(state("c" + std::to_string(RenderQueue::kMaxClients), 9)));
}

TEST(FrameCache, KeepsTheNewestFramesAndCountsHits) {
  FrameCache cache(2);
  EXPECT_EQ(cache.find("a"), nullptr);
  cache.put("a", frame("A"));
  cache.put("b", frame("B"));
  ASSERT_NE(cache.find("a"), nullptr);
  EXPECT_EQ(cache.find("a")->png, "A");
  EXPECT_EQ(cache.hits(), 2u);
  cache.put("c", frame("C"));  // a is the oldest put: it goes
  EXPECT_EQ(cache.find("a"), nullptr);
  EXPECT_EQ(cache.find("b")->png, "B");
  EXPECT_EQ(cache.find("c")->png, "C");
  FrameCache none(0);
  none.put("a", frame("A"));
  EXPECT_EQ(none.find("a"), nullptr);
}

}  // namespace
}  // namespace rotviz::app
