#pragma once
// The policy law's network in flight: the table service's active slot, which
// a committed upload replaces at a guidance release (SPEC §9).
#include "fsw/gnc/policy_guidance.hpp"
#include "fsw/tables/table_service.hpp"

namespace syncarm::app {

class TableModelSource final : public gnc::ModelSource {
 public:
  explicit TableModelSource(const tables::TableService& t) noexcept : m_tables(t) {}
  const nn::MlpModel* activeModel() const noexcept override { return m_tables.activeModel(); }

 private:
  const tables::TableService& m_tables;
};

}  // namespace syncarm::app
