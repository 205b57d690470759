// The event-driven engine: disks in free flight under gravity, periodic in x, a bottom wall,
// a piston (or a bulk box periodic in z), advanced from event to event.
//
// Design: every body keeps a local clock (its state is exact at its own time t and is moved
// on only when it takes part in an event), so an event costs O(neighbours) (the event
// calendar is O(1) per update), never O(N). Each body holds one slot in the calendar
// (core/engine/event_queue.hpp): its earliest predicted event. A prediction involving a partner
// records the partner's collision count; a popped event whose partner has collided since is
// stale and the body is simply predicted again. The clock is rebased to zero periodically so
// event times keep their digits in long runs.
//
// Memory order: in a large system the disks' records are renumbered every few collisions per
// particle into the order of their cells along a curve (core/engine/cell_order.hpp), so a
// prediction finds its partners' records in the cache lines next to its own instead of all
// over memory. Every index inside the engine is the internal one; the public reads take and
// give the disk's id, its index at the start (a given start's order, a random start's draw),
// which never changes.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/engine/archive.hpp"
#include "core/engine/domain_calendar.hpp"
#include "core/engine/domains.hpp"
#include "core/engine/event.hpp"
#include "core/engine/event_queue.hpp"
#include "core/engine/grid.hpp"
#include "core/engine/lane_pool.hpp"
#include "core/engine/rng.hpp"
#include "core/engine/scene.hpp"
#include "core/engine/tally.hpp"

namespace vp {

// An invariant of the engine broke; the message names the bodies, the event and the time.
struct EngineError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DiskState {
  double x, z;    // centre at local time t
  double vx, vz;  // velocity at local time t
  double t;       // local clock
};

struct PistonState {
  double z;  // lower face height Z at local time t
  double v;  // velocity V at local time t
  double t;  // local clock
};

struct Counters {
  std::uint64_t events = 0;      // valid events processed (collisions, crossings)
  std::uint64_t pair = 0;        // disk-disk collisions
  std::uint64_t wall = 0;        // disk-wall collisions
  std::uint64_t piston = 0;      // disk-piston collisions
  std::uint64_t tc_elastic = 0;  // disk-disk collisions the TC model made elastic
  std::uint64_t crossings = 0;   // cell crossings (disks) and row crossings (piston)
  std::uint64_t stale = 0;       // popped predictions found out of date
  std::uint64_t rebases = 0;     // clock rebases
};

// Tuning that does not change the physics (only speed and round-off).
struct EngineTuning {
  double column_target = 0;          // wanted column width (0: automatic)
  double row_target = 0;             // wanted row height (0: automatic)
  std::uint64_t rebase_every = 0;    // valid events between clock rebases (0: automatic)
  bool never_rebase = false;         // one clock for the whole run: bench/energy_drift measures what rebasing buys
  std::uint64_t renumber_every = 0;  // valid events between renumberings into memory order (0: automatic)
  bool never_renumber = false;       // the disks kept in their ids' order (tests compare the two)
  // Region by region (the bulk box only): the grid cut into domains_x x domains_z domains
  // (core/engine/domains.hpp), each with its own calendar; advance_to then processes each
  // domain's private events on their own and the events near the domains' boundaries in the
  // global order, with the sequential engine's trajectory under time_schedule. 1 x 1: off.
  int domains_x = 1, domains_z = 1;
  int domain_threads = 1;  // threads sharing the domains (the trajectory is the same for every count)
  // The clock's rebase and the memory order's renumbering at times instead of event counts,
  // and out-of-date predictions renewed at their own time instead of the last event's: the
  // rules under which the order of events in different regions cannot change a trajectory
  // (implied by domains; the sequential engine with it gives their trajectory).
  bool time_schedule = false;
  double rebase_interval = 0;  // time schedule: rebase at least this often in time (0: by the clock's digits alone)
  bool undo_always = false;  // region by region: every near event undoes the private events run past it, needed or not
                             // (tests the undo)
};

// What region-by-region processing did (EngineTuning::domains_x/z): not part of the state.
struct DomainStats {
  std::uint64_t windows = 0;           // advance_to calls' stretches between barriers (rebase, renumbering, target)
  std::uint64_t private_events = 0;    // processed inside one domain (renewals of out-of-date predictions included)
  std::uint64_t near_events = 0;       // processed in the global order
  std::uint64_t conflicts = 0;         // near events that found their domain's private events run past them
  std::uint64_t rolled_back = 0;       // private events undone by those conflicts (and processed again)
  std::uint64_t undo_records_max = 0;  // the longest undo log held by one domain
  std::uint64_t idle_rounds = 0;       // rounds a thread found nothing to do in its domains (waiting)
  double idle_seconds = 0;             // the time threads spent in such rounds, summed over the threads
  double window_seconds = 0;   // the wall time of the windows' threaded part (idle share: idle / (threads x this))
  std::uint64_t backoffs = 0;  // times the threads waited so much that the next windows ran on one thread
};

class Engine {
 public:
  // A random non-overlapping start with Maxwellian velocities, from (scene.seed, stream).
  Engine(const SceneParams& scene, std::uint64_t stream, EngineTuning tuning = {});
  // A given start (tests); disks must not overlap and must lie between wall and piston.
  Engine(const SceneParams& scene, const std::vector<DiskState>& disks, PistonState piston, std::uint64_t stream,
         EngineTuning tuning = {});

  const SceneParams& scene() const { return scene_; }

  // ---- stepping -------------------------------------------------------------------
  bool step();  // one valid event; false if nothing can ever happen again
  void advance_events(std::uint64_t count);
  void advance_to(double time);  // every event with time <= `time`; does not move any body
  // advance_to up to the first rebase on the way, that rebase included: a caller keeping times
  // of its own shifts them by last_shift() once the epoch has changed (region by region, one
  // window on the domains' threads).
  void advance_window(double time);
  void advance_collisions_per_particle(double tau);  // until 2 * pair / N >= tau
  double now() const { return now_; }                // time of the last event, current epoch
  // Time of the next event that really happens (out-of-date predictions are renewed first;
  // no body moves). Any time from now() up to it may be read.
  double next_event_time();
  double tau() const { return 2.0 * static_cast<double>(counters_.pair) / scene_.n; }
  const Counters& counters() const { return counters_; }
  // The last valid event processed (kind, body, partner for disk_disk, time), for tests and
  // tools: the disks by id, the piston as body N.
  Event last_event() const {
    Event e = last_event_;
    if (e.partner >= 0) e.partner = external_id_[static_cast<std::size_t>(e.partner)];
    return e;
  }
  int last_event_body() const {
    return last_event_body_ >= 0 && last_event_body_ < scene_.n
               ? external_id_[static_cast<std::size_t>(last_event_body_)]
               : last_event_body_;
  }

  // ---- clock epochs -----------------------------------------------------------------
  // Times are kept relative to the last rebase; absolute time = time_offset() + now().
  std::uint64_t epoch() const { return counters_.rebases; }
  double last_shift() const { return last_shift_; }
  double time_offset() const { return time_offset_; }

  // ---- pure reads (never change the trajectory) ---------------------------------------
  // Disks by id (0 .. N-1, stable; see memory order above).
  int disks() const { return scene_.n; }
  void disk_at(int id, double time, double& x, double& z, double& vx, double& vz) const {
    motion_at(internal_index_[static_cast<std::size_t>(id)], time, x, z, vx, vz);
  }
  double piston_height_at(double time) const;
  double piston_velocity_at(double time) const;
  const DiskState& disk_state(int id) const {
    return disk_[static_cast<std::size_t>(internal_index_[static_cast<std::size_t>(id)])];
  }
  // The memory order: the internal index of the disk of id `id`, and the reverse; the cell
  // grid (grid()) names disks by internal index.
  int internal_index(int id) const { return internal_index_[static_cast<std::size_t>(id)]; }
  int disk_id(int index) const { return external_id_[static_cast<std::size_t>(index)]; }
  std::uint64_t renumberings() const { return renumberings_; }
  void renumber_now() { renumber(); }  // (tests and tools: the ids, and so the trajectory, stay)
  const PistonState& piston_state() const { return piston_; }
  const Grid& grid() const { return grid_; }
  int piston_row() const { return piston_row_; }
  double total_energy() const;       // kinetic + potential of disks and piston, at now()
  std::uint64_t state_hash() const;  // over the disks in id order: the memory order leaves it as it is
  std::size_t memory_bytes() const;  // heap memory held by the engine's state and grid
  // Region by region: the number of domains (1 when off) and what processing by them did.
  int domains() const { return by_domains_ ? domain_map_.domains() : 1; }
  const DomainStats& domain_stats() const { return domain_stats_; }

  // Overlaps beyond 1e-9 d (and beyond the round-off of coordinates as large as theirs),
  // disks outside wall..piston, cell bookkeeping, queue order.
  void validate() const;  // throws EngineError

  // ---- checkpoints ------------------------------------------------------------------
  // Every piece of mutable state, byte for byte: a restored engine continues bit-identically.
  template <class Archive>
  void serialize(Archive& a);
  // An engine of `scene` with the state read from `a` (validated); throws CheckpointError.
  // The tuning must give the time schedule and the domains' cut the state was written with
  // (the checkpoint says which schedule; the number of threads is free).
  template <class Archive>
  static std::unique_ptr<Engine> restore(const SceneParams& scene, Archive& a, EngineTuning tuning = {});
  void attach_dwell(DwellHistogram* dwell) { dwell_ = dwell; }

  // ---- measurement ------------------------------------------------------------------
  // While measuring, piston flights are integrated exactly into tally() (heights from z_ref)
  // and, if given, into the dwell histogram of Z.
  void start_measuring(double z_ref, DwellHistogram* dwell);
  double z_ref() const { return z_ref_; }
  void stop_measuring();
  void flush();  // integrate the piston's flight up to now()
  Tally& tally() { return tally_; }
  const Tally& tally() const { return tally_; }

  // Predicts every body again from now() (after a rebase; the hook for live parameter
  // changes, which the viewer will need).
  void reset_predictions();

 private:
  Engine(const SceneParams& scene, EngineTuning tuning, std::uint64_t stream);  // members only
  void init_common();
  void place_random(Rng& rng);
  void build_grid();
  std::vector<double> equal_count_rows(double per_row, double nominal) const;
  struct Kinematics {
    double x, z, vx, vz;  // at now()
  };
  Kinematics kinematics(int i, double now) const;
  void motion_at(int i, double time, double& x, double& z, double& vx, double& vz) const;  // internal index
  Event boundary_events(int i, const Kinematics& k, double now) const;
  struct CellRef {
    int cell;
    double shift_x, shift_z;  // image shift of the cell's members (periodic wraps)
  };
  bool neighbour_cell(int col, int row, CellRef& ref) const;
  // The pair scans (engine_predict.cpp says when each is used).
  template <bool all_images_x>
  // (Predictions and the events of disks take the time they happen at, `now`, rather than
  // reading the engine's clock: region by region, each domain's events have their own.)
  void try_partner(int i, int j, double shift_x, double shift_z, const Kinematics& k, double now, Event& best) const;
  void scan_cells(int i, const CellRef* cells, int cell_count, const Kinematics& k, double now, Event& best) const;
  void scan_two_columns(int i, const CellRef* cells, int cell_count, const Kinematics& k, double now,
                        Event& best) const;
  void scan_mirrored_cells(int i, const CellRef* cells, int cell_count, const Kinematics& k, double now,
                           Event& best) const;
  void scan_gathered_cells(int i, const CellRef* cells, int cell_count, const Kinematics& k, double now,
                           Event& best) const;
  void scan_rows(int i, int lo, int hi, const Kinematics& k, double now, Event& best) const;
  void schedule(int i, Event pair, const Kinematics& k, double now);
  void predict(int i, double now);
  void predict(int i) { predict(i, now_); }
  void predict_after_crossing(int i, int side, double now);
  void predict_piston_row();
  bool is_stale(int slot) const;
  void settle();
  void settle_on_schedule();
  bool step_on_schedule();
  void refresh_piston_contact(int i);
  double piston_contact_time(int i) const;
  void advance_disk(int i, double time);
  void sync(int i);  // copy the disk's state to its cell's mirror (after every change)
  void sync_all();
  void advance_piston(double time);
  void handle(int slot, const Event& e, Counters& count);          // the switch over event kinds (at e.time)
  void process(int slot, double t);                                // the event of the slot at time t (the clock set)
  void watch_clock(int slot, double t);                            // watchdogs: a clock run back or stuck,
  void watch_dilution();                                           // a gas that never collides,
  void watch_collapse(int i, int j, double approach, double now);  // an inelastic collapse
  bool rebase_due();
  // The time schedule (EngineTuning::time_schedule): renewals of out-of-date tops before
  // `limit` (the earlier of the rebase horizon and the next renumbering), then either when due.
  void keep_time_schedule();
  double schedule_limit() const;
  void renew_stale(int slot, double time);  // predicts the slot again from its own time (time schedule)
  void set_renumber_time(std::uint64_t events_in_interval);
  // the watchdogs' failures: the message, out of the event loop ([[noreturn]]: they throw)
  [[noreturn, gnu::cold, gnu::noinline]] void clock_failure(int slot, double t) const { clock_failure(slot, t, now_); }
  [[noreturn, gnu::cold, gnu::noinline]] void clock_failure(int slot, double t, double clock) const;
  [[noreturn, gnu::cold, gnu::noinline]] void dilution_failure() const;
  [[noreturn, gnu::cold, gnu::noinline]] void collapse_failure(int k, int partner, double rapid_gap) const;
  double pair_restitution(int i, int j, double now, Counters& count);  // alpha, or 1 under the TC model
  void do_pair(int i, int j, double now, Counters& count);
  void add_pair_sums(int i, double now, double virial, double loss);  // a collision into the tally
  void do_wall(int i);
  void do_piston(int i);
  void do_crossing(int i, int side, double now, Counters& count);
  void do_piston_row(int side);
  void rebase();
  void set_rebase_horizon();
  bool renumber_due();
  void renumber();   // the disks' records into the cells' curve order
  bool index_ids();  // internal_index_ from external_id_; false unless the ids are 0 .. N-1 once each
  std::string describe(int i) const;

  // ---- region by region (engine_domains.cpp) ----------------------------------------------
  int slot_domain(int slot) const { return slot == scene_.n ? 0 : domain_map_.domain_of(grid_.cell_of(slot)); }
  double slot_time(int slot) const {  // the slot's time in the calendar holding it
    return by_domains_ ? domain_queues_[static_cast<std::size_t>(slot_domain(slot))].time_of(slot)
                       : queue_.time_of(slot);
  }
  void prefetch_slot(int slot) const {  // a hint: the slot's calendar entries
    if (by_domains_)
      prefetch_domain_slot(slot);
    else
      queue_.prefetch(slot);
  }
  void prefetch_domain_slot(int slot) const;   // (only in this thread's own domain: another's may be growing)
  void set_slot_time(int slot, double time) {  // the slot's time in its calendar
    if (by_domains_)
      set_domain_slot_time(slot, time);
    else
      queue_.update(slot, time);
  }
  void set_domain_slot_time(int slot, double time);  // (another thread's domain: posted to it)
  void reset_calendars();                            // every slot at never, in the calendars the grid's shape gives
  void deal_calendar();                    // (restore) the times read into queue_ dealt out to the domains' calendars
  void rebuild_calendars();                // each calendar's bucket width from its events
  void leave_domain(int i, int old_cell);  // a disk that crossed into another domain leaves its calendar
  struct Key {                             // an event's place in the global order: earlier time, then lower slot
    double time;
    int slot;
    bool operator<(const Key& o) const { return time < o.time || (time == o.time && slot < o.slot); }
  };
  Key domain_head(int domain);            // the domain calendar's first slot and time
  Key global_head();                      // the earliest of the domains' heads (every calendar's tops renewed)
  bool event_is_private(int slot) const;  // its every cell (before and after) of private depth
  struct alignas(64) Lane {  // one thread's counts while running domains (a cache line apart from the next)
    Counters counters;
    DomainStats stats;
    double near_clock = 0;  // time of its last near event (the clock watchdog)
  };
  void process_in_lane(int slot, Counters& count);              // the event, its counts into `count`
  void run_in_lane(const Key& key, double& clock, Lane& lane);  // renewed if out of date, else processed
  void run_private(int domain, double limit, Lane& lane);
  void roll_back(int domain, const Key& key, Lane& lane);            // the domain's private events after `key` undone
  void trim_logs(const Key& settled, int first_domain, int stride);  // records before `settled` dropped
  Key publish(int domain);    // posts taken into the calendar; the head published and returned
  Key published(int domain);  // the head a domain last published (lowered by posts)
  bool near_event_first(int domain, const Key& head);
  void process_near(int domain, const Key& head, int first, int stride, Lane& lane);
  void run_domains(int first, int stride, double limit, Lane& lane);
  void back_off_if_waiting(const std::vector<Lane>& lanes, double seconds);
  void advance_by_regions(double time, bool one_epoch);  // every key with time <= `time` (one_epoch: to a rebase)
  bool run_window(double time);                          // one window: false once `time` is reached
  void commit_pair_sums();       // the window's collisions into the tally, domain by domain in the global order
  struct CellOrdered {           // the disks' positions at now(), cell by cell (for validate)
    std::vector<int> start, id;  // cell c's members are id[start[c]] .. id[start[c + 1] - 1]
    std::vector<double> x, z;
  };
  void check_overlaps(int c, const CellOrdered& cells, const std::string& when) const;

  const SceneParams scene_;
  const EngineTuning tuning_;
  const double g_;       // gravity acting (0 in the periodic box)
  const double radius_;  // d/2
  const double piston_mass_;
  Rng rng_;

  // A disk's record, one cache line: its state and what its events read and write along with
  // it. Every prediction that names a partner reads the partner's count, every collision the
  // collapse watchdog's fields: in one line they cost a large box one cache miss per disk, not
  // three (and a 40-byte state alone straddled two lines every other disk).
  struct alignas(64) DiskRecord : DiskState {
    std::uint64_t count;    // collisions so far (a prediction naming the disk is stale once it changes)
    double last_collision;  // time of its last disk-disk collision (TC model, collapse watchdog)
    std::uint32_t rapid;    // run of collisions in quick succession (collapse watchdog)
  };
  static_assert(sizeof(DiskRecord) == 64, "a disk's record is one cache line");
  std::vector<DiskRecord> disk_;
  // The records as the checkpoint's four arrays, and back (arrays of unequal lengths leave no
  // records: restore refuses them).
  struct DiskArrays {
    std::vector<DiskState> states;
    std::vector<std::uint64_t> counts;
    std::vector<double> last_collisions;
    std::vector<std::uint32_t> rapids;
  };
  DiskArrays disk_arrays() const;
  void set_disk_records(const DiskArrays& arrays);
  std::vector<int> external_id_;      // per disk: its id (the memory order's inverse is internal_index_)
  std::vector<int> internal_index_;   // per id: the disk's index (derived from external_id_)
  std::vector<int> cell_curve_;       // the grid's cells in curve order (derived: made when first needed)
  std::uint64_t renumber_every_ = 0;  // 0: never
  std::uint64_t events_since_renumber_ = 0;
  std::uint64_t renumberings_ = 0;
  std::uint64_t events_without_collision_ = 0;
  double speed_scale_ = 1;  // rms speed of the start: floor of the collapse watchdog's speeds
  std::uint64_t no_collision_limit_ = 0;
  PistonState piston_{0, 0, 0};
  std::uint64_t piston_count_ = 0;
  int piston_row_ = 0;  // row of Z - d/2
  // Disks in this row or above may reach the piston before their next crossing (one row of
  // slack against round-off at row boundaries); the one rule behind every piston prediction.
  int piston_reach_row() const { return piston_row_ - 1; }

  Grid grid_;
  EventQueue queue_;
  std::vector<Event> events_;     // slot per disk, slot N for the piston
  std::vector<Event> best_pair_;  // per disk: earliest disk-disk candidate (absolute time)
  double now_ = 0;
  double time_offset_ = 0;
  double last_shift_ = 0;
  std::uint64_t rebase_every_ = 0;
  double rebase_horizon_ = 0;  // rebase once now() passes this (clock digits)
  std::uint64_t events_since_rebase_ = 0;
  std::uint64_t events_at_same_time_ = 0;
  double grid_built_z_ = 0;  // piston height the grid was sized for
  bool time_schedule_ = false;
  double renumber_at_ = 0;        // time schedule: renumber before the first event from this time
  double renumber_interval_ = 0;  // (time schedule) the time kEventsPerRenumbering events per disk took last
  std::uint64_t events_at_renumber_ = 0;

  Counters counters_;
  Event last_event_;
  int last_event_body_ = -1;
  bool measuring_ = false;
  double z_ref_ = 0;
  double integrated_until_ = 0;
  DwellHistogram* dwell_ = nullptr;
  Tally tally_;

  // Region by region (engine_domains.cpp).
  struct Undo {  // what a private event changed, to undo it
    Key key;
    int bodies;  // 1 or 2
    int body[2];
    DiskRecord record[2];
    Event event[2], best[2];
    int old_cell, old_slot;  // a crossing's cell and member slot before (old_cell -1 otherwise)
    double last_time;        // the domain's private clock before
    std::uint8_t counted;    // what the event added to the counts: bits events, pair, crossings, stale, tc_elastic
  };
  void save_undo(int domain, const Key& key, Lane& lane);
  struct alignas(64) DomainSync {  // a domain's published head and the posts other domains made to it
    std::mutex mutex;              // writers of the head, and the posts
    std::vector<Key> posted;       // (time, slot) to set in its calendar
    // The head, read without the lock (a sequence lock: the version is odd while it changes).
    std::atomic<std::uint64_t> version{0};
    std::atomic<double> time{0};
    std::atomic<int> slot{0};
    Key read() const;
    void write(const Key& k);  // (under the mutex, or with one thread)
  };
  std::vector<DomainSync> domain_sync_;
  bool posting_ = false;            // threads share the domains: another domain's calendar is posted to
  std::atomic<bool> abort_{false};  // a thread failed: the others stop
  bool by_domains_ = false;
  DomainMap domain_map_;
  std::vector<DomainCalendar> domain_queues_;
  std::vector<std::int32_t> domain_slot_of_;  // each body's slot in its domain's calendar (DomainCalendar)
  // While measuring, each domain's collisions of a window, summed into the tally at its end in
  // the global order (commit_pair_sums): the same sums whichever thread ran them and whichever
  // private events were undone (whose entries go with them).
  struct PairSum {
    Key key;
    double virial, loss;
  };
  // What a domain's thread alone writes while a window runs, a cache line apart from the next
  // domain's (adjacent, two threads' writes to one line would pass it to and fro).
  struct alignas(64) DomainRun {
    std::vector<Undo> undo;      // in its processing order
    std::size_t undo_first = 0;  // records before it are final
    double private_clock = 0;    // time of its last private event (the clock watchdog)
    std::vector<PairSum> pair_sums;
  };
  std::vector<DomainRun> domain_run_;
  std::unique_ptr<LanePool> lane_pool_;  // the domains' threads (domain_threads > 1), made at the first window
  // Threads that wait more than they work (cores busy with other work) run the next windows on
  // one thread, twice as many after each try that waits again (run_window).
  int lanes_off_ = 0;      // windows still to run on one thread
  int lanes_backoff_ = 0;  // windows on one thread after the next try that waits
  bool in_lanes_ = false;  // a window's threads are running (each domain's sums are its own)
  DomainStats domain_stats_;
};

// The reads are inline: the pair scans call them for every partner they try.
inline void Engine::motion_at(int i, double time, double& x, double& z, double& vx, double& vz) const {
  const DiskState& s = disk_[i];
  const double dt = time - s.t;
  x = s.x + s.vx * dt;
  z = s.z + s.vz * dt - 0.5 * g_ * dt * dt;
  vx = s.vx;
  vz = s.vz - g_ * dt;
}

inline double Engine::piston_height_at(double time) const {
  const double dt = time - piston_.t;
  return piston_.z + piston_.v * dt - 0.5 * g_ * dt * dt;
}

inline double Engine::piston_velocity_at(double time) const {
  return piston_.v - g_ * (time - piston_.t);
}

template <class Archive>
void Engine::serialize(Archive& a) {
  bool schedule = time_schedule_;
  a.io(schedule);
  if (schedule != time_schedule_)
    throw CheckpointError(schedule
                              ? "the state was written under the time schedule (region by region), this engine runs "
                                "without it"
                              : "the state was written without the time schedule, this engine runs under it "
                                "(region by region)");
  std::uint64_t rng[4];
  if constexpr (!Archive::reading) std::copy(rng_.state(), rng_.state() + 4, rng);
  for (auto& w : rng) a.io(w);
  if constexpr (Archive::reading) rng_.set_state(rng);
  DiskArrays disks;
  if constexpr (!Archive::reading) disks = disk_arrays();
  a.io(disks.states);
  a.io(disks.counts);
  a.io(disks.last_collisions);
  a.io(disks.rapids);
  if constexpr (Archive::reading) set_disk_records(disks);
  a.io(external_id_);
  a.io(renumber_every_);
  a.io(events_since_renumber_);
  a.io(renumberings_);
  a.io(events_without_collision_);
  a.io(speed_scale_);
  a.io(no_collision_limit_);
  a.io(piston_);
  a.io(piston_count_);
  a.io(piston_row_);
  grid_.serialize(a);
  if constexpr (!Archive::reading) {
    // The domains' calendars as one: each slot's time (the order needs no more); restore()
    // deals them out again.
    if (by_domains_) {
      std::vector<double> times(static_cast<std::size_t>(scene_.n) + 1);
      for (int slot = 0; slot <= scene_.n; ++slot) times[static_cast<std::size_t>(slot)] = slot_time(slot);
      a.io(times);
    } else {
      queue_.serialize(a);
    }
  } else {
    queue_.serialize(a);
  }
  a.io(events_);
  a.io(best_pair_);
  a.io(now_);
  a.io(time_offset_);
  a.io(last_shift_);
  a.io(rebase_every_);
  a.io(rebase_horizon_);
  a.io(events_since_rebase_);
  a.io(events_at_same_time_);
  a.io(grid_built_z_);
  a.io(counters_);
  a.io(last_event_);
  a.io(last_event_body_);
  a.io(measuring_);
  a.io(z_ref_);
  a.io(integrated_until_);
  a.io(tally_);
  if (time_schedule_) {
    a.io(renumber_at_);
    a.io(renumber_interval_);
    a.io(events_at_renumber_);
  }
}

template <class Archive>
std::unique_ptr<Engine> Engine::restore(const SceneParams& scene, Archive& a, EngineTuning tuning) {
  std::unique_ptr<Engine> e(new Engine(scene, tuning, 0));
  e->serialize(a);
  const auto n = static_cast<std::size_t>(scene.n);
  if (e->disk_.size() != n || e->events_.size() != n + 1 || e->best_pair_.size() != n || e->external_id_.size() != n)
    throw CheckpointError("engine state does not match the scene (n = " + std::to_string(scene.n) + ")");
  if (!e->index_ids()) throw CheckpointError("engine state: the disks' ids are not a permutation of 0 .. N-1");
  if (!e->grid_.consistent(scene.n, scene.width)) throw CheckpointError("engine state: inconsistent cell grid");
  if (!e->queue_.consistent(scene.n + 1)) throw CheckpointError("engine state: inconsistent event queue");
  auto bad_event = [&](const Event& ev) {
    return static_cast<int>(ev.kind) > static_cast<int>(EventKind::piston_row) || ev.partner < -1 ||
           ev.partner >= scene.n || (ev.kind == EventKind::disk_disk && ev.partner < 0) || ev.side > 3;
  };
  for (std::size_t slot = 0; slot <= n; ++slot) {
    const Event& ev = e->events_[slot];
    // the piston's slot (N) holds piston-row crossings, the disks' slots never do
    const bool piston_slot = slot == n, piston_kind = ev.kind == EventKind::piston_row;
    if (bad_event(ev) || (piston_kind != piston_slot && ev.kind != EventKind::none))
      throw CheckpointError("engine state: impossible predicted event");
  }
  for (const auto& ev : e->best_pair_)
    if (bad_event(ev)) throw CheckpointError("engine state: impossible pair candidate");
  if (e->grid_.min_row_height() < scene.diameter)
    throw CheckpointError("engine state: a grid row thinner than a diameter");
  if (e->piston_row_ < 0 || e->piston_row_ >= e->grid_.shape().nz || e->last_event_body_ < -1 ||
      e->last_event_body_ > scene.n)
    throw CheckpointError("engine state: index out of range");
  e->sync_all();  // the cells' mirrors of the disk states are derived data
  if (e->by_domains_) e->deal_calendar();
  try {
    e->validate();
  } catch (const EngineError& err) {
    throw CheckpointError(std::string("engine state is inconsistent: ") + err.what());
  }
  return e;
}

}  // namespace vp
